#include "view/Colouring.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <map>
#include <vtkColorTransferFunction.h>
#include <vtkLookupTable.h>
#include <vtkMath.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVariant.h>

#include "cropcloud/parallel.h"
#include "cropcloud/units.h"

namespace cc::ui {
namespace {

// Viridis control points: perceptually ordered and readable for colour-blind users.
const double kViridis[][3] = {{0.267, 0.005, 0.329}, {0.283, 0.141, 0.458}, {0.254, 0.265, 0.530},
                              {0.207, 0.372, 0.553}, {0.164, 0.471, 0.558}, {0.128, 0.567, 0.551},
                              {0.135, 0.659, 0.518}, {0.267, 0.749, 0.441}, {0.478, 0.821, 0.318},
                              {0.741, 0.873, 0.150}, {0.993, 0.906, 0.144}};

vtkSmartPointer<vtkColorTransferFunction> ramp(double lo, double hi) {
  auto f = vtkSmartPointer<vtkColorTransferFunction>::New();
  const int n = 11;
  for (int i = 0; i < n; ++i)
    f->AddRGBPoint(lo + (hi - lo) * i / (n - 1), kViridis[i][0], kViridis[i][1], kViridis[i][2]);
  return f;
}

// Points per chunk of the colouring loops, spread over the threads (--threads, CROPCLOUD_THREADS): colouring
// 20 M points is worth it.
constexpr size_t kColourChunk = size_t(1) << 20;

// 1st and 99th percentiles of a sample of values (a stride sample keeps this fast on 20 M points).
template <class V>
std::pair<double, double> robustRange(size_t n, const V& value) {
  std::vector<float> s;
  const size_t step = std::max<size_t>(1, n / 200000);
  for (size_t i = 0; i < n; i += step)
    if (std::isfinite(value(i))) s.push_back(value(i));
  if (s.empty()) return {0, 1};
  const size_t a = s.size() / 100, b = s.size() - 1 - s.size() / 100;
  std::nth_element(s.begin(), s.begin() + a, s.end());
  const double lo = s[a];
  std::nth_element(s.begin(), s.begin() + b, s.end());
  const double hi = s[b];
  return {lo, hi > lo ? hi : lo + 1};
}

// value(i): the quantity of point i (float; non-finite values get the ramp's first colour).
template <class V>
Colouring continuous(size_t n, const V& value, const QString& title) {
  const auto [lo, hi] = robustRange(n, value);
  auto f = ramp(lo, hi);
  unsigned char table[256][3];
  for (int i = 0; i < 256; ++i) {
    double c[3];
    f->GetColor(lo + (hi - lo) * i / 255.0, c);
    for (int k = 0; k < 3; ++k) table[i][k] = static_cast<unsigned char>(std::lround(c[k] * 255));
  }
  auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(static_cast<vtkIdType>(n));
  unsigned char* out = rgb->GetPointer(0);
  const double scale = 255.0 / (hi - lo);
  parallelChunks(n, kColourChunk, [&](size_t begin, size_t end, const std::atomic<bool>&) {
    for (size_t i = begin; i < end; ++i) {
      const float v = value(i);
      const int k = std::isfinite(v) ? std::clamp(static_cast<int>((v - lo) * scale), 0, 255) : 0;
      std::copy(table[k], table[k] + 3, out + 3 * i);
    }
  });
  // Six labels: enough decimals to tell neighbours apart, whether the span is 60 m of forest, 0.2 m of lettuce or
  // 200 intensity steps (which get none).
  const double step = (hi - lo) / 5;
  const int decimals = std::clamp(1 - static_cast<int>(std::floor(std::log10(step))), 0, 6);
  return {rgb, f, title, QString("%.%1f").arg(decimals), {}};
}

Colouring continuous(const std::vector<float>& v, const QString& title) {
  return continuous(v.size(), [&v](size_t i) { return v[i]; }, title);
}

void categoryColour(int c, unsigned char out[3]) {
  // Golden-angle hues give neighbouring ids clearly different colours.
  const double h = std::fmod(c * 0.618033988749895, 1.0);
  double rgb[3];
  vtkMath::HSVToRGB(h, 0.65, 0.95, rgb, rgb + 1, rgb + 2);
  for (int k = 0; k < 3; ++k) out[k] = static_cast<unsigned char>(rgb[k] * 255);
}

constexpr size_t kMaxLegendCategories = 16;

Colouring categorical(const std::vector<int>& labels, const QString& title, bool asprs) {
  // Labels are small integers (classes, cluster and plot numbers): flat tables instead of a std::map lookup for
  // each of 20 M points, unless the ids are spread too widely for that.
  const auto [mnIt, mxIt] = std::minmax_element(labels.begin(), labels.end());
  const int64_t lo = labels.empty() ? 0 : *mnIt, span = labels.empty() ? 1 : int64_t(*mxIt) - lo + 1;
  const bool flat = span <= (int64_t(1) << 22);
  std::map<int, size_t> present;
  if (flat) {
    std::vector<size_t> count(static_cast<size_t>(span), 0);
    for (int l : labels) ++count[static_cast<size_t>(l - lo)];
    for (int64_t k = 0; k < span; ++k)
      if (count[size_t(k)]) present[static_cast<int>(k + lo)] = count[size_t(k)];
  } else {
    for (int l : labels) ++present[l];
  }
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->IndexedLookupOn();
  lut->SetNumberOfTableValues(static_cast<vtkIdType>(std::min<size_t>(present.size(), 64)));
  std::map<int, std::array<unsigned char, 3>> colour;
  static const std::map<int, std::array<unsigned char, 3>> kAsprs = {
      {0, {160, 160, 160}}, {1, {200, 200, 200}}, {2, {166, 118, 60}}, {3, {144, 238, 144}},
      {4, {60, 179, 60}},   {5, {0, 110, 0}},     {6, {220, 60, 60}},  {7, {255, 0, 255}},
      {9, {60, 120, 255}},  {17, {255, 200, 0}}};
  vtkIdType slot = 0;
  for (const auto& [l, n] : present) {
    std::array<unsigned char, 3> c{};
    if (l < 0)
      c = {90, 90, 90};
    else if (asprs && kAsprs.count(l))
      c = kAsprs.at(l);
    else
      categoryColour(l, c.data());
    colour[l] = c;
    if (slot < lut->GetNumberOfTableValues()) {
      lut->SetTableValue(slot++, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
      lut->SetAnnotation(vtkVariant(l), (asprs ? className(l) : l < 0 ? QString("none") : QString::number(l))
                                            .toStdString());
    }
  }
  auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(static_cast<vtkIdType>(labels.size()));
  unsigned char* out = rgb->GetPointer(0);
  if (flat) {
    std::vector<std::array<unsigned char, 3>> table(static_cast<size_t>(span));
    for (const auto& [l, c] : colour) table[static_cast<size_t>(l - lo)] = c;
    parallelChunks(labels.size(), kColourChunk, [&](size_t begin, size_t end, const std::atomic<bool>&) {
      for (size_t i = begin; i < end; ++i) {
        const auto& c = table[static_cast<size_t>(labels[i] - lo)];
        std::copy(c.begin(), c.end(), out + 3 * i);
      }
    });
  } else {
    for (size_t i = 0; i < labels.size(); ++i)
      std::copy(colour[labels[i]].begin(), colour[labels[i]].end(), out + 3 * i);
  }
  // A legend of more swatches than fit the view's height is unreadable; with many plots or clusters the ids
  // are on the map (plot labels) or in the tables instead.
  if (present.size() > kMaxLegendCategories) return {rgb, nullptr, title, "%.2f", {}};
  return {rgb, lut, title, "%.2f", {}};
}

}  // namespace

QString colourByName(ColourBy c) {
  switch (c) {
    case ColourBy::Elevation: return "Elevation";
    case ColourBy::Height: return "Height above ground";
    case ColourBy::Intensity: return "Intensity";
    case ColourBy::Classification: return "Classification";
    case ColourBy::Rgb: return "RGB";
    case ColourBy::Cluster: return "Cluster";
    case ColourBy::Plot: return "Plot";
  }
  return {};
}

QString className(int c) {
  static const std::map<int, const char*> names = {
      {0, "never classified"}, {1, "unclassified"}, {2, "ground"}, {3, "low vegetation"},
      {4, "medium vegetation"}, {5, "high vegetation"}, {6, "building"}, {7, "noise"},
      {9, "water"}, {17, "bridge"}};
  auto it = names.find(c);
  return QString("%1 %2").arg(c).arg(it == names.end() ? "other" : it->second);
}

bool hasRealRgb(const Map& map) {
  for (const auto& c : map.rgb)
    if (c[0] || c[1] || c[2]) return true;
  return false;
}

Colouring colourMap(const Map& map, ColourBy mode, const std::vector<float>* heights,
                    const std::vector<int>* labels) {
  const QString unit = QString::fromStdString(crsLengthUnit(map.crs).symbol);
  if (mode == ColourBy::Height && heights && heights->size() == map.size())
    return continuous(*heights, "Height above z-ref (" + unit + ")");
  if (mode == ColourBy::Intensity && map.hasIntensity())
    return continuous(map.size(), [&map](size_t i) { return static_cast<float>(map.intensity[i]); }, "Intensity");
  if (mode == ColourBy::Classification && map.hasClassification())
    return categorical(std::vector<int>(map.classification.begin(), map.classification.end()), "Class", true);
  if ((mode == ColourBy::Cluster || mode == ColourBy::Plot) && labels && labels->size() == map.size())
    return categorical(*labels, colourByName(mode), false);
  QString note = colourByName(mode) + " not available";
  uint16_t mx = 0;
  if (mode == ColourBy::Rgb && map.hasRgb())
    for (const auto& c : map.rgb) mx = std::max({mx, c[0], c[1], c[2]});
  // Some writers fill the RGB fields of formats 2/3/7 with zeros: black points on the dark background, with no
  // hint why. Elevation instead, saying so.
  if (mode == ColourBy::Rgb && map.hasRgb() && mx == 0) note = "RGB is all zero in this file";
  if (mode == ColourBy::Rgb && map.hasRgb() && mx > 0) {
    auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
    rgb->SetNumberOfComponents(3);
    rgb->SetNumberOfTuples(static_cast<vtkIdType>(map.size()));
    unsigned char* out = rgb->GetPointer(0);
    // LAS stores 16-bit channels, but many writers put 8-bit values in them: scale by the actual maximum.
    const double s = mx > 255 ? 255.0 / 65535.0 : 1.0;
    for (size_t i = 0; i < map.size(); ++i)
      for (int k = 0; k < 3; ++k) out[3 * i + k] = static_cast<unsigned char>(map.rgb[i][k] * s);
    return {rgb, nullptr, "RGB", "%.2f", {}};
  }
  const double z0 = map.offset.z();
  const auto* pts = map.points.data();
  Colouring c = continuous(map.size(), [pts, z0](size_t i) { return static_cast<float>(pts[i].z() + z0); }, "Elevation (" + unit + ")");
  if (mode != ColourBy::Elevation) c.note = note + ": coloured by elevation";
  return c;
}

}  // namespace cc::ui
