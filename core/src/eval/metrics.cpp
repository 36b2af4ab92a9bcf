#include <algorithm>
#include <cmath>
#include <map>

#include "cropcloud/error.h"
#include "cropcloud/eval.h"

namespace cc {

namespace {

// "furrow,tree" -> {"furrow", "tree"}; blanks around the names are ignored.
std::vector<std::string> keyColumns(const std::string& key) {
  std::vector<std::string> out;
  size_t a = 0;
  for (;;) {
    const size_t b = key.find(',', a);
    std::string name = key.substr(a, b == std::string::npos ? std::string::npos : b - a);
    name.erase(0, name.find_first_not_of(" \t"));
    name.erase(name.find_last_not_of(" \t") + 1);
    if (name.empty()) throwUsage("--key", "empty column name in the key '" + key + "'", "e.g. --key furrow,tree");
    out.push_back(name);
    if (b == std::string::npos) return out;
    a = b + 1;
  }
}

// A key cell as it is compared: whole numbers in any spelling ("7", "07", "7.0") match each other, since
// hand-kept sheets and exported tables rarely agree on that; any other text must match exactly.
std::string keyPart(const std::string& cell) {
  double v;
  if (parseNumber(cell, v) && v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(int64_t(v));
  return cell;
}

}  // namespace

JoinedValues joinByKey(const CsvTable& truth, const CsvTable& est, const std::string& key,
                       const std::string& truthColumn, const std::string& estimateColumn) {
  const std::vector<std::string> names = keyColumns(key);
  std::vector<size_t> tk, ek;
  for (const std::string& n : names) tk.push_back(truth.column(n)), ek.push_back(est.column(n));
  const size_t tv = truth.column(truthColumn), ev = est.column(estimateColumn);
  auto index = [](const CsvTable& t, const std::vector<size_t>& cols) {
    std::map<std::string, size_t> m;
    for (size_t r = 0; r < t.rows.size(); ++r) {
      std::string k;
      for (size_t c = 0; c < cols.size(); ++c) k += (c ? "," : "") + keyPart(t.rows[r][cols[c]]);
      if (!m.emplace(k, r).second)
        throwInput(t.path, "key '" + k + "' appears twice (row " + std::to_string(r + 2) + ")",
                   "a key must identify one row; several columns join as --key furrow,tree");
    }
    return m;
  };
  const auto ti = index(truth, tk), ei = index(est, ek);
  JoinedValues j;
  for (const auto& [k, r] : ti) {
    const auto it = ei.find(k);
    if (it == ei.end()) {
      j.unmatchedTruth.push_back(k);
      continue;
    }
    double a, b;
    if (!parseNumber(truth.rows[r][tv], a) || !parseNumber(est.rows[it->second][ev], b)) {
      j.missing.push_back(k);
      continue;
    }
    j.keys.push_back(k);
    j.truth.push_back(a);
    j.estimate.push_back(b);
  }
  for (const auto& [k, r] : ei)
    if (!ti.count(k)) j.unmatchedEstimate.push_back(k);
  return j;
}

AgreementMetrics agreement(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) throwUsage("evaluate", "truth and estimate lists differ in length");
  if (x.size() < 2) throwUsage("evaluate", "at least two matched values are needed", "check the key column");
  AgreementMetrics m;
  const size_t n = x.size();
  m.n = n;
  for (size_t i = 0; i < n; ++i) {
    m.meanTruth += x[i];
    m.meanEstimate += y[i];
  }
  m.meanTruth /= double(n);
  m.meanEstimate /= double(n);
  double sse = 0, sxx = 0, syy = 0, sxy = 0, bias = 0, pct = 0;
  for (size_t i = 0; i < n; ++i) {
    if (x[i] == 0) throwProcessing("evaluate", "a truth value is 0: percent differences are undefined");
    const double e = y[i] - x[i];
    sse += e * e;
    bias += e;
    pct += std::abs(e) / std::abs(x[i]);
    sxx += (x[i] - m.meanTruth) * (x[i] - m.meanTruth);
    syy += (y[i] - m.meanEstimate) * (y[i] - m.meanEstimate);
    sxy += (x[i] - m.meanTruth) * (y[i] - m.meanEstimate);
  }
  if (!(sxx > 0)) throwProcessing("evaluate", "the truth values do not vary: R² is undefined");
  m.rmse = std::sqrt(sse / double(n));
  m.bias = bias / double(n);
  m.r2Determination = 1 - sse / sxx;
  m.r2Pearson = syy > 0 ? sxy * sxy / (sxx * syy) : 0.0;
  m.meanAbsPercentDiff = 100 * pct / double(n);
  m.eePercent = 100 * std::abs(m.meanEstimate - m.meanTruth) / std::abs(m.meanTruth);
  return m;
}

PositionMatch matchPositions(const std::vector<Eigen::Vector2d>& truth, const std::vector<Eigen::Vector2d>& est,
                             double maxD) {
  if (!(maxD > 0) || !std::isfinite(maxD)) throwUsage("max-distance", "the matching distance must be > 0 metres");
  if (truth.empty()) throwUsage("truth", "no true positions to match against");
  for (const auto* v : {&truth, &est})
    for (const auto& p : *v)
      if (!p.allFinite()) throwUsage("positions", "a position is not finite");
  // Candidate pairs through a grid of cell maxD over the estimates.
  std::map<std::pair<long long, long long>, std::vector<size_t>> cells;
  auto cellOf = [&](const Eigen::Vector2d& p) {
    return std::make_pair((long long)std::floor(p.x() / maxD), (long long)std::floor(p.y() / maxD));
  };
  for (size_t e = 0; e < est.size(); ++e) cells[cellOf(est[e])].push_back(e);
  struct Cand {
    double d;
    size_t t, e;
  };
  std::vector<Cand> cand;
  for (size_t t = 0; t < truth.size(); ++t) {
    const auto c = cellOf(truth[t]);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        const auto it = cells.find({c.first + dx, c.second + dy});
        if (it == cells.end()) continue;
        for (size_t e : it->second) {
          const double d = (truth[t] - est[e]).norm();
          if (d <= maxD) cand.push_back({d, t, e});
        }
      }
  }
  std::sort(cand.begin(), cand.end(), [](const Cand& a, const Cand& b) {
    return a.d != b.d ? a.d < b.d : (a.t != b.t ? a.t < b.t : a.e < b.e);
  });
  std::vector<bool> tUsed(truth.size()), eUsed(est.size());
  PositionMatch m;
  m.truthCount = truth.size();
  m.estimateCount = est.size();
  for (const Cand& c : cand) {
    if (tUsed[c.t] || eUsed[c.e]) continue;
    tUsed[c.t] = eUsed[c.e] = true;
    m.pairs.emplace_back(c.t, c.e);
    m.distancesM.push_back(c.d);
  }
  for (size_t t = 0; t < truth.size(); ++t)
    if (!tUsed[t]) m.missedTruth.push_back(t);
  for (size_t e = 0; e < est.size(); ++e)
    if (!eUsed[e]) m.falseEstimates.push_back(e);
  const double k = double(m.pairs.size());
  m.detectionRate = k / double(truth.size());
  m.falsePositiveRate = double(m.falseEstimates.size()) / double(truth.size());
  m.falseDiscoveryRate = est.empty() ? 0.0 : double(m.falseEstimates.size()) / double(est.size());
  if (k > 0) {
    double s = 0, s2 = 0;
    for (double d : m.distancesM) s += d, s2 += d * d;
    m.meanDistanceM = s / k;
    m.rmseM = std::sqrt(s2 / k);
    m.sdDistanceM = std::sqrt(std::max(0.0, s2 / k - m.meanDistanceM * m.meanDistanceM));
  }
  return m;
}

}  // namespace cc
