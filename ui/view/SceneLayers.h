// Drawing of the project's geometric layers into overlays: the z-ref (picked points and the plane as a wire
// grid) and the trees of seed 002 (yellow x + red circle per tree, dashed red lines between consecutive trees,
// dotted furrow lines, the furrow-to-furrow distance in green, labels "F1 T3").
#pragma once
#include "view/Overlay.h"

namespace cc::ui {
class ProjectModel;

void drawZRef(const ProjectModel& model, Overlay& overlay);
// z: elevation (local frame) at which the plan-view marks are drawn (just above the canopy).
void drawTrees(const ProjectModel& model, Overlay& overlay, double z);
// The plot grid: every enabled cell's outline (orange; the selected plot cyan, disabled cells dashed grey) and its
// id label ("R03C07").
void drawPlots(const ProjectModel& model, Overlay& overlay, double z);

}  // namespace cc::ui
