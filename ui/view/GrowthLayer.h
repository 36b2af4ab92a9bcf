// The growth region of seed 000's pasture method in the view: the region's outline (white) and the outer edge of
// the perimeter band whose points give each date's ground plane (dashed white), with a label.
#pragma once
#include "view/Overlay.h"

namespace cc::ui {
class ProjectModel;

// z: elevation (local frame) of the plan-view lines.
void drawGrowthRegion(const ProjectModel& model, Overlay& overlay, double z);

}  // namespace cc::ui
