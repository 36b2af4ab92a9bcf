#include "plots/grid_fit.h"

#include <algorithm>
#include <cmath>
#include <complex>

#include "cropcloud/error.h"

namespace cc::plots_detail {
namespace {

// What a gap between plots is (the rule that tells plots from plants repeating inside one canopy): plots are
// separated by alleys where the canopy breaks, plants of a hedge or a drill row by a thinning of one canopy. A
// folded profile whose emptiest part keeps more than kGapShare of its plateau has no gap. Below kBreakShare the
// canopy breaks: a gap, whatever its shape. In between (a narrow alley, blurred by the bins and the residual
// angle, reached 0.06-0.2 on 4.5 m plots with 0.2 m alleys) the pulse must be a plateau with steep sides, at
// least kPlateauShare of the pitch wide at half height: a canopy thinning smoothly between plants is about half
// (a hedge whose density between plants fell to 20-30 % of its peak: 0.5-0.6 of the pitch), and was read as one
// plot per plant.
constexpr double kGapShare = 0.35, kBreakShare = 0.1, kPlateauShare = 0.75;

// Distances from the centre bin of a folded profile to where the pulse around it falls to half its plateau, on
// its left and its right, with linear interpolation at the edges. Walked on the profile smoothed over 3 bins, as
// the plateau and the one-pulse test read it: on a sparse row of 7 plots (4000 points) one raw bin inside the
// pulse dipped below half, stopped the walk 0.1 m short, and the rest of the pulse read as a second one.
void halfMaxEdges(const std::vector<double>& prof, size_t centre, double binM, double& left, double& right) {
  const size_t n = prof.size();
  std::vector<double> sm(n);
  double plateau = 0;
  for (size_t i = 0; i < n; ++i) {
    sm[i] = (prof[(i + n - 1) % n] + prof[i] + prof[(i + 1) % n]) / 3;
    plateau = std::max(plateau, sm[i]);
  }
  const double half = 0.5 * plateau;
  left = right = 0;
  if (!(half > 0)) return;
  // Walk out from the centre on each side until the profile drops below half (circularly, at most n bins).
  auto edge = [&](int dir) {
    for (size_t s = 1; s < n; ++s) {
      const double a = sm[(centre + n + dir * int(s - 1)) % n], b = sm[(centre + n + dir * int(s)) % n];
      // The crossing between a and b; a centre already below half has none on this side (a - b can be ~0 there,
      // which gave extents of -6e12 m on a field maize scan).
      if (b < half) return (double(s) - 1 + std::clamp((a - half) / std::max(a - b, 1e-12), 0.0, 1.0)) * binM;
    }
    return double(n) * binM;
  };
  left = edge(-1), right = edge(+1);
}

// An axis whose alleys are too few to repeat (two to four plots along it: one to three alleys, where the
// autocorrelation has no second gap to pair a first with): the plots are the canopy's pieces between clear interior
// breaks, when they look like plots of one trial: two to four pieces (more would have repeated), each at least
// kMinPieceM long, of one length (within 20 % of their median) and evenly spaced (within 10 % of the median
// spacing). A break is a run of the 3-bin profile under kGapShare of the canopy's median level reaching
// kNarrowBreakShare; one not reaching kBreakShare also needs plateaus (kPlateauShare of the spacing wide at half
// the level), the hedge rule of the folded profiles. Found on random trials: rows of two 4.1-4.9 m plots with
// 0.2 m alleys read as one 9 m plot per row, and a 1 x 2 trial with a 1.4 m alley as one plot.
constexpr double kNarrowBreakShare = 0.2, kMinPieceM = 0.3;
constexpr size_t kMaxPieces = 4;

bool piecesBetweenBreaks(const std::vector<double>& h, double binM, double a, double b, AxisFit& f) {
  const size_t nb = h.size();
  if (nb < 8) return false;
  std::vector<double> sm(nb);
  for (size_t i = 0; i < nb; ++i)
    sm[i] = (h[i == 0 ? 0 : i - 1] + h[i] + h[std::min(nb - 1, i + 1)]) / 3;
  const size_t ia = size_t(std::clamp((a - f.lo) / binM, 0.0, double(nb - 1)));
  const size_t ib = size_t(std::clamp((b - f.lo) / binM, 0.0, double(nb - 1)));
  if (ib < ia + 8) return false;
  std::vector<double> inside(sm.begin() + long(ia), sm.begin() + long(ib) + 1);
  std::nth_element(inside.begin(), inside.begin() + long(inside.size() / 2), inside.end());
  const double level = inside[inside.size() / 2], half = 0.5 * level;
  if (!(level > 0)) return false;
  // Breaks strictly inside [ia, ib] with canopy at half the level on both sides.
  struct Run { size_t b, e; double low; };
  std::vector<Run> breaks;
  for (size_t i = ia; i <= ib;) {
    if (sm[i] >= kGapShare * level) { ++i; continue; }
    Run r{i, i, sm[i]};
    while (r.e + 1 <= ib && sm[r.e + 1] < kGapShare * level) r.low = std::min(r.low, sm[++r.e]);
    i = r.e + 1;
    bool leftCanopy = false, rightCanopy = false;
    for (size_t k = ia; k < r.b && !leftCanopy; ++k) leftCanopy = sm[k] >= half;
    for (size_t k = r.e + 1; k <= ib && !rightCanopy; ++k) rightCanopy = sm[k] >= half;
    if (leftCanopy && rightCanopy && r.low <= kNarrowBreakShare * level) breaks.push_back(r);
  }
  if (breaks.empty() || breaks.size() + 1 > kMaxPieces) return false;
  // Each piece between its half-level crossings (linear between bin centres).
  std::vector<double> lo, hi;
  bool clean = true;
  for (size_t k = 0; k <= breaks.size(); ++k) {
    const size_t from = k == 0 ? ia : breaks[k - 1].e + 1, to = k == breaks.size() ? ib : breaks[k].b - 1;
    if (to < from) return false;
    size_t first = from, last = to;
    while (first < to && sm[first] < half) ++first;
    while (last > from && sm[last] < half) --last;
    if (sm[first] < half || last < first) return false;
    auto cross = [&](size_t in, size_t out) {  // in >= half, out < half (or the piece's end)
      if (out == in || sm[out] >= half) return (double(in) + 0.5) * binM;
      const double t = (sm[in] - half) / std::max(sm[in] - sm[out], 1e-12);
      return (double(in) + 0.5 + (double(out) - double(in)) * std::clamp(t, 0.0, 1.0)) * binM;
    };
    lo.push_back(f.lo + cross(first, first > 0 ? first - 1 : first));
    hi.push_back(f.lo + cross(last, std::min(nb - 1, last + 1)));
    if (k < breaks.size()) clean = clean && breaks[k].low <= kBreakShare * level;
  }
  // The outer ends: the canopy's own range, as a single plot's extent reads it.
  lo.front() = std::max(lo.front(), a), hi.back() = std::min(hi.back(), b);
  const size_t n = lo.size();
  std::vector<double> len(n), centre(n), spacing;
  for (size_t k = 0; k < n; ++k) len[k] = hi[k] - lo[k], centre[k] = 0.5 * (lo[k] + hi[k]);
  for (size_t k = 1; k < n; ++k) spacing.push_back(centre[k] - centre[k - 1]);
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  };
  const double L = median(len), P = median(spacing);
  if (!(L >= std::max(kMinPieceM, 4 * binM)) || !(P > L)) return false;
  for (double l : len)
    if (std::abs(l - L) > 0.2 * L) return false;
  for (double s : spacing)
    if (std::abs(s - P) > 0.1 * P) return false;
  if (!clean && L < kPlateauShare * P) return false;
  // Centres by least squares on their index: the pitch and the first centre.
  double sk = 0, sx = 0, skk = 0, skx = 0;
  for (size_t k = 0; k < n; ++k) sk += double(k), sx += centre[k], skk += double(k * k), skx += double(k) * centre[k];
  const double det = double(n) * skk - sk * sk;
  f.pitchM = (double(n) * skx - sk * sx) / det;
  f.centre0 = (sx - f.pitchM * sk) / double(n);
  f.extentM = std::min(L, f.pitchM);
  f.periodic = true;
  return true;
}

}  // namespace

AxisFit fitAxis(const std::vector<double>& x, double binM, const char* axisName, bool mayRepeat) {
  if (x.size() < 8) throwProcessing("plot grid", std::string("too few canopy points along ") + axisName);
  AxisFit f;
  const auto [mn, mx] = std::minmax_element(x.begin(), x.end());
  f.lo = *mn, f.hi = *mx;
  const size_t nb = size_t(std::ceil((f.hi - f.lo) / binM)) + 1;
  std::vector<double> h(nb, 0.0);
  for (double v : x) h[std::min(nb - 1, size_t((v - f.lo) / binM))] += 1;
  double mean = 0;
  for (double c : h) mean += c;
  mean /= double(nb);
  std::vector<double> z(nb);
  for (size_t i = 0; i < nb; ++i) z[i] = h[i] - mean;

  // Unbiased autocorrelation up to lags leaving a quarter of the profile overlapping: two plots along the axis
  // (pitch + extent long) overlap by their extent, at least a quarter for gaps up to twice the plot's size.
  const size_t maxLag = nb >= 8 ? nb - std::max<size_t>(4, nb / 4) : 0;
  std::vector<double> r(maxLag + 2, 0.0);
  for (size_t L = 0; L <= maxLag + 1 && L < nb; ++L) {
    double s = 0;
    for (size_t i = 0; i + L < nb; ++i) s += z[i] * z[i + L];
    r[L] = s / double(nb - L);
  }
  std::vector<double> pos(nb);
  for (size_t i = 0; i < nb; ++i) pos[i] = (double(i) + 0.5) * binM;  // relative to lo

  // A candidate pitch (autocorrelation peak at lag L): refined where the profile's first harmonics are strongest, then
  // the phase (a symmetric pulse centred at c has its fundamental's argument at 2 pi c / P) and the profile folded
  // on it. It is the plots' pitch only when the folded profile has a gap: the drill rows inside a plot repeat too,
  // but the ear layer fills the spaces between them.
  auto tryPitch = [&](size_t L, AxisFit& out) {
    const double den = r[L - 1] - 2 * r[L] + r[L + 1];
    const double delta = den < 0 ? 0.5 * (r[L - 1] - r[L + 1]) / den : 0.0;
    const double p0 = (double(L) + std::clamp(delta, -0.5, 0.5)) * binM;
    auto fundamental = [&](double P) {
      std::complex<double> s = 0;
      for (size_t i = 0; i < nb; ++i) s += z[i] * std::polar(1.0, 2 * M_PI * pos[i] / P);
      return s;
    };
    // The fundamental alone peaks broadly when the gaps are narrow (a 0.2 m alley between 4 m plots puts little
    // power in it), which on six plots moved the pitch 7 cm; the first harmonics together peak where the gaps line
    // up.
    const int harmonics = int(std::clamp(std::floor(p0 / (4 * binM)), 1.0, 8.0));
    std::vector<std::complex<double>> acc(static_cast<size_t>(harmonics));
    auto power = [&](double P) {
      std::fill(acc.begin(), acc.end(), std::complex<double>(0));
      for (size_t i = 0; i < nb; ++i) {
        const std::complex<double> w = std::polar(1.0, 2 * M_PI * pos[i] / P);
        std::complex<double> wm = w;
        for (int m = 0; m < harmonics; ++m, wm *= w) acc[size_t(m)] += z[i] * wm;
      }
      double s = 0;
      for (const auto& a : acc) s += std::norm(a);
      return s;
    };
    double bestP = p0, bestMag = power(p0);
    for (double step : {0.05 * binM, 0.005 * binM}) {
      const double c = bestP;
      for (int s = -30; s <= 30; ++s) {
        const double P = c + s * step;
        const double m = power(P);
        if (m > bestMag) bestMag = m, bestP = P;
      }
    }
    double c = std::arg(fundamental(bestP)) / (2 * M_PI) * bestP;
    if (c < 0) c += bestP;
    // The plots' own centres settle it: each period's centroid of canopy, fitted by a line over the periods. On ten
    // rows of plots of uneven heights the harmonics peaked 9 cm off the 3.1 m pitch (the drill rows inside the plots
    // add power of their own), which put the outer rows' boxes half off their plots. Passes after the second are
    // kept only while they sharpen the folded profile: on twelve 4.9 m plots with 1.2 m alleys the autocorrelation
    // peaked at 5.76 m of 6.1 and two passes stopped at 6.01 m, a metre off at the last plot; letting every pass
    // through walked rows of five and twelve plots off their pitch altogether.
    auto foldContrast = [&](double P) {
      const size_t nf = std::max<size_t>(4, size_t(std::round(P / binM)));
      std::vector<double> s(nf, 0.0), n(nf, 0.0);
      for (size_t i = 0; i < nb; ++i) {
        const double d = pos[i] - P * std::floor(pos[i] / P);
        const size_t k = std::min(nf - 1, size_t(d / P * double(nf)));
        s[k] += h[i], n[k] += 1;
      }
      double m1 = 0, m2 = 0, w = 0;
      for (size_t k = 0; k < nf; ++k)
        if (n[k] > 0) m1 += s[k], m2 += s[k] * s[k] / n[k], w += n[k];
      return w > 0 && m1 > 0 ? m2 * w / (m1 * m1) : 0.0;  // mean square over square mean of the folded bins
    };
    double kept = bestP, keptC = c, keptContrast = -1;
    for (int pass = 0; pass < 12; ++pass) {
      const long k0 = long(std::floor((pos.front() - c) / bestP + 0.5)), k1 = long(std::ceil((pos.back() - c) / bestP - 0.5));
      double sw = 0, sk = 0, sx = 0, skk = 0, skx = 0;
      size_t windows = 0;
      for (long k = k0; k <= k1; ++k) {
        const double a = c + (double(k) - 0.5) * bestP, b = a + bestP;
        double m = 0, mx = 0;
        for (size_t i = size_t(std::max(0.0, std::floor(a / binM))); i < nb && pos[i] < b; ++i)
          if (pos[i] >= a) m += h[i], mx += h[i] * pos[i];
        if (!(m > 0)) continue;
        const double x = mx / m;
        sw += m, sk += m * double(k), sx += m * x, skk += m * double(k) * double(k), skx += m * double(k) * x;
        ++windows;
      }
      const double det = sw * skk - sk * sk;
      if (windows < 3 || !(det > 0)) break;
      const double P = (sw * skx - sk * sx) / det;
      if (!(std::abs(P - bestP) < 0.1 * bestP)) break;
      const bool settled = std::abs(P - bestP) < 0.02 * binM;
      bestP = P;
      c = std::arg(fundamental(bestP)) / (2 * M_PI) * bestP;
      if (c < 0) c += bestP;
      if (pass >= 1) {
        const double contrast = foldContrast(bestP);
        if (pass == 1 || contrast > keptContrast) kept = bestP, keptC = c, keptContrast = contrast;
      } else {
        kept = bestP, keptC = c;
      }
      if (settled) break;
    }
    bestP = kept, c = keptC;
    const size_t nf = std::max<size_t>(4, size_t(std::round(bestP / binM)));
    const double fb = bestP / double(nf);
    std::vector<double> fsum(nf, 0.0), fcnt(nf, 0.0);
    for (size_t i = 0; i < nb; ++i) {
      double d = pos[i] - c + 0.5 * fb;
      d -= bestP * std::floor(d / bestP);
      const size_t k = std::min(nf - 1, size_t(d / fb));
      fsum[k] += h[i];
      fcnt[k] += 1;
    }
    for (size_t k = 0; k < nf; ++k) fsum[k] = fcnt[k] > 0 ? fsum[k] / fcnt[k] : 0.0;
    double lowest = 1e300, plateau = 0;
    for (size_t k = 0; k < nf; ++k) {
      const double s = (fsum[(k + nf - 1) % nf] + fsum[k] + fsum[(k + 1) % nf]) / 3;
      lowest = std::min(lowest, s), plateau = std::max(plateau, s);
    }
    if (!(plateau > 0) || lowest > kGapShare * plateau) return false;
    // No plateau at the phase: not a plot pitch (plants or drill rows repeating inside one plot).
    double left, right;
    halfMaxEdges(fsum, 0, fb, left, right);
    const double extent = std::min(left + right, bestP);
    if (!(extent > binM)) return false;
    if (lowest > kBreakShare * plateau && extent < kPlateauShare * bestP) return false;
    // The pulse's own centre: the fundamental's phase sat 0.1-0.2 m off it on a row of four plots of uneven height.
    const double shift = 0.5 * (right - left);
    // One pulse per pitch: a multiple of a plant spacing folds several plants into one period.
    for (size_t k = 0; k < nf; ++k) {
      double d = std::abs((k <= nf / 2 ? double(k) : double(k) - double(nf)) * fb - shift);
      d = std::min(d, bestP - d);
      const double sm = (fsum[(k + nf - 1) % nf] + fsum[k] + fsum[(k + 1) % nf]) / 3;
      if (d > 0.5 * extent + 2 * fb && sm >= 0.5 * plateau) return false;
    }
    // Two plots at least inside the canopy's range: a fold over a pitch that does not divide the range gives its
    // end bins (partial, or empty beyond the last point) a folded bin of their own, a "gap" no alley made. A
    // column of three 2.9 m plots read as two plots per plot (pitch 1.78 m), a row of two 4.8 m plots with a 0.2 m
    // alley as two 6.8 m plots 7.1 m apart: each has one pulse inside its range.
    const double first = c + shift, span = f.hi - f.lo, margin = 0.25 * extent;
    const double kLo = std::ceil((margin - first) / bestP), kHi = std::floor((span - margin - first) / bestP);
    if (kHi - kLo < 1) return false;
    // The outermost boxes end where the canopy does (its first and last bins at half the plateau, on the profile
    // smoothed over 3 bins: a stray return does not move them): on two rows of 1.5 m plots with a 0.2 m alley a
    // fold at 2.11 m (boxes 1.9 m wide) put its single gap on the alley and both boxes 0.4 m beyond the canopy.
    {
      size_t cs = nb, ce = 0;
      for (size_t i = 0; i < nb; ++i) {
        const double v = (h[i == 0 ? 0 : i - 1] + h[i] + h[std::min(nb - 1, i + 1)]) / 3;
        if (v >= 0.5 * plateau) cs = std::min(cs, i), ce = i;
      }
      if (cs > ce) return false;
      const double from = double(cs) * binM, to = double(ce + 1) * binM, tol = std::max(2 * binM, 0.1 * extent);
      const double k0 = std::ceil((from - first) / bestP), k1 = std::floor((to - first) / bestP);
      if (first + k0 * bestP - 0.5 * extent < from - tol || first + k1 * bestP + 0.5 * extent > to + tol) return false;
    }
    out.pitchM = bestP;
    out.extentM = extent;
    out.centre0 = f.lo + c + shift;
    return true;
  };

  // Candidates: autocorrelation peaks after the first trough holding 15 % of r(0) without its counting noise (the
  // bins' Poisson variance, their mean count, correlates at lag 0 only; on a sparse row of eleven plots with 0.3 m
  // alleys, three points a bin, it held r(0) several times over the profile's own variance, hiding the pitch's peak),
  // at most half of r(0) taken off. The first reaching 60 % of the highest is tried first (the highest can be a
  // multiple of the pitch), then the others by lag.
  const double signal0 = std::max(r[0] - mean, 0.5 * r[0]);
  size_t start = 1;
  while (start < maxLag && r[start] > 0) ++start;
  std::vector<size_t> peaks;
  size_t best = 0;
  for (size_t L = start; L <= maxLag; ++L)
    if (L >= 1 && r[L] > r[L - 1] && r[L] >= r[L + 1] && r[L] > 0.15 * signal0) {
      peaks.push_back(L);
      if (best == 0 || r[L] > r[best]) best = L;
    }
  if (best > 0 && mayRepeat) {
    for (size_t L : peaks)
      if (r[L] >= 0.6 * r[best]) {
        best = L;
        break;
      }
    std::vector<size_t> order{best};
    for (size_t L : peaks)
      if (L != best) order.push_back(L);
    for (size_t L : order)
      if (tryPitch(L, f)) return f;
  }
  // The canopy's own range, from its 0.5 % and 99.5 % quantiles (a stray return does not stretch it) scaled to the
  // whole of an even canopy. The half-maximum width around the profile's highest bin read one plant of a vine row
  // whose canopy thins between plants (1.0 of 12 m).
  double a, b, span;
  {
    std::vector<double> q(x);
    const size_t n = q.size(), ja = size_t(0.005 * double(n - 1)), jb = size_t(std::ceil(0.995 * double(n - 1)));
    std::nth_element(q.begin(), q.begin() + long(ja), q.end());
    a = q[ja];
    std::nth_element(q.begin(), q.begin() + long(jb), q.end());
    b = q[jb];
    span = (b - a) / (double(jb - ja) / double(n - 1));
  }
  if (mayRepeat && piecesBetweenBreaks(h, binM, a - 0.5 * (span - (b - a)), b + 0.5 * (span - (b - a)), f)) return f;
  // One plot along this axis (or plots touching along it).
  f.extentM = std::max(span, binM);
  f.centre0 = 0.5 * (a + b);
  f.pitchM = std::max(f.extentM, binM) * 1.5;
  f.periodic = false;
  return f;
}

double gridSharpness(const std::vector<Eigen::Vector2d>& pts, double a, double binM) {
  const Eigen::Vector2d u(std::cos(a), std::sin(a)), v(-u.y(), u.x());
  double total = 0;
  for (const Eigen::Vector2d& axis : {u, v}) {
    double lo = 1e300, hi = -1e300;
    for (const auto& p : pts) {
      const double t = p.dot(axis);
      lo = std::min(lo, t), hi = std::max(hi, t);
    }
    std::vector<uint32_t> h(size_t((hi - lo) / binM) + 1, 0);
    for (const auto& p : pts) ++h[size_t((p.dot(axis) - lo) / binM)];
    double s = 0;
    for (uint32_t c : h) s += double(c) * double(c);
    total += s;
  }
  return total / (double(pts.size()) * double(pts.size()));
}

double refineAngle(const std::vector<Eigen::Vector2d>& pts, double a0, double halfRange, double step, double binM) {
  double best = a0, bestS = gridSharpness(pts, a0, binM);
  double lo = a0 - halfRange, hi = a0 + halfRange;
  // The coarse scan follows a best found on its border (up to 4 more ranges each way): the voted angle of 12
  // large plots with narrow alleys was 3 degrees off, and the angle stuck 0.76 degrees from the truth filled the
  // 0.2 m alleys of the profile with the canopy of the next row.
  auto scan = [&](double from, double to) {
    for (double a = from; a <= to + 1e-12; a += step) {
      const double s = gridSharpness(pts, a, binM);
      if (s > bestS) bestS = s, best = a;
    }
  };
  scan(lo, hi);
  // The whole quarter-turn scanned already: the criterion repeats every 90 degrees.
  const bool whole = halfRange >= M_PI / 4 - 1e-9;
  for (int more = 0; !whole && more < 4 && best <= lo + step; ++more) scan(lo - halfRange, lo - step), lo -= halfRange;
  for (int more = 0; !whole && more < 4 && best >= hi - step; ++more) scan(hi + step, hi + halfRange), hi += halfRange;
  lo = best - step, hi = best + step;
  step /= 8;
  for (int pass = 1; pass < 3; ++pass) {
    for (double a = lo; a <= hi + 1e-12; a += step) {
      const double s = gridSharpness(pts, a, binM);
      if (s > bestS) bestS = s, best = a;
    }
    lo = best - step, hi = best + step;
    step /= 8;
  }
  return best;
}

int cellOfPoint(const GridFit& g, const Eigen::Vector2d& p) {
  const Eigen::Vector2d u(std::cos(g.angleRad), std::sin(g.angleRad)), v(-u.y(), u.x());
  const double pu = p.dot(u), pv = p.dot(v);
  const double ku = std::round((pu - g.u.centre0) / g.u.pitchM), kv = std::round((pv - g.v.centre0) / g.v.pitchM);
  if (std::abs(pu - g.u.centre0 - ku * g.u.pitchM) > 0.5 * g.u.extentM) return -1;
  if (std::abs(pv - g.v.centre0 - kv * g.v.pitchM) > 0.5 * g.v.extentM) return -1;
  const long c = long(ku) - g.firstCol, r = long(kv) - g.firstRow;
  if (c < 0 || r < 0 || c >= g.cols || r >= g.rows) return -1;
  return int(r * g.cols + c);
}

void splitAxis(AxisFit& a, int n) {
  if (a.periodic || n <= 1) return;
  const double lo = a.centre0 - 0.5 * a.extentM;
  a.pitchM = a.extentM / n;
  a.extentM = a.pitchM;
  a.centre0 = lo + 0.5 * a.pitchM;
}

bool boxSizeDoubtful(const GridFit& fit, const std::vector<Eigen::Vector2d>& canopy) {
  size_t outside = 0;
  for (const auto& p : canopy) outside += cellOfPoint(fit, p) < 0;
  return double(outside) > 0.15 * double(canopy.size());
}

}  // namespace cc::plots_detail
