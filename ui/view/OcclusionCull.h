// OcclusionCull: for one camera, the points of a cloud that can show in at least one pixel. Software OpenGL pays
// for every point it is given, and a 20 M point map on a 1.4 M pixel view hides most of them behind others, so at
// rest the view draws only these: the same picture as drawing every point, for a fraction of the cost.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace cc::ui {

// The camera as the GPU sees it (VTK conventions: camera looks down -z of the view frame).
struct CullView {
  Eigen::Matrix4d worldToClip = Eigen::Matrix4d::Identity();  // projection * view, aspect of the viewport
  Eigen::Vector4d eyeDepth = Eigen::Vector4d(0, 0, -1, 0);    // distance in front of the camera = eyeDepth . (p, 1)
  double nearM = 0.01, farM = 1000;                            // clipping range, distances in front of the camera
  bool parallel = false;
  int widthPx = 1, heightPx = 1;  // viewport in framebuffer pixels
  double pointSizePx = 2;         // side of the square each point covers
};

// Ascending indices of the points (xyz: 3 floats per point; visible: 1 = drawn, empty = all) that are front-most,
// within the 24-bit depth buffer's resolution, in some pixel they may cover. Conservative: a point is left out only
// when every pixel it could touch is certainly covered by a nearer point. Same result for any thread count.
std::vector<uint32_t> frontPoints(const float* xyz, size_t count, const std::vector<uint8_t>& visible,
                                  const CullView& view);

}  // namespace cc::ui
