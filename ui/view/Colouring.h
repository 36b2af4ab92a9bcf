// Colour modes of the map layer: a per-point RGB array and the lookup table the legend shows. Continuous modes
// (elevation, height above ground, intensity) stretch a viridis-like ramp over the 1st-99th percentile so a few
// outliers do not flatten the picture; categorical modes (classification, cluster, plot) get a category legend
// while they have at most 16 categories (more swatches than that cannot be read; plot ids are on the map).
#pragma once
#include <QString>
#include <vector>
#include <vtkSmartPointer.h>

#include "cropcloud/map.h"

#include <vtkUnsignedCharArray.h>
#include <vtkScalarsToColors.h>

namespace cc::ui {

enum class ColourBy { Elevation, Height, Intensity, Classification, Rgb, Cluster, Plot };
QString colourByName(ColourBy c);

struct Colouring {
  vtkSmartPointer<vtkUnsignedCharArray> rgb;  // 3 components per point
  vtkSmartPointer<vtkScalarsToColors> lut;    // for the legend; null = no legend (RGB)
  QString title;
  QString labelFormat = "%.2f";  // printf format of the legend's numbers (continuous modes)
  QString note;                  // why the mode asked for is not what is shown; "" when it is
};

// heights: per point height above ground (Height mode); labels: per point category, -1 = none (Cluster/Plot).
// Falls back to Elevation when the mode's data is missing (or RGB is all zero), and says why in the note.
// Whether the map carries colours worth showing: RGB fields that are not all zero (some writers fill them with zeros).
bool hasRealRgb(const Map& map);
Colouring colourMap(const Map& map, ColourBy mode, const std::vector<float>* heights,
                    const std::vector<int>* labels);

// ASPRS class name for the legend ("2 ground").
QString className(int cls);

}  // namespace cc::ui
