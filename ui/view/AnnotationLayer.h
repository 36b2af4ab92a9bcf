// The "Annotations" layer (issue 5 tool 5): markers as magenta dots with a cross, polygons as magenta outlines,
// each with its label (and "*" when it has a note); the selected annotation in cyan with its vertices.
#pragma once
#include "view/Overlay.h"

namespace cc::ui {
class ProjectModel;

// z: elevation (local frame) of the plan-view marks.
void drawAnnotations(const ProjectModel& model, Overlay& overlay, double z);

}  // namespace cc::ui
