// Validation against hand measurements (seed 002: RMSE, R², Ee; seed 004: detection rate, false positives, mean
// distance, sd and RMSE of matched plant positions) and the small CSV table reader the evaluate command and the
// trial-design join use. Tables are joined by a key column, never by row order; unmatched keys are reported.
#pragma once
#include <Eigen/Core>
#include <string>
#include <vector>

namespace cc {

// A CSV table: first row = header; comma separated; fields may be double-quoted ("" is a quote inside); CRLF and a
// UTF-8 BOM are tolerated; blank lines are skipped. A row with a different field count is an Input error.
struct CsvTable {
  std::string path;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // Index of a column (exact name, else case-insensitive); throws Input naming the file and the columns present.
  size_t column(const std::string& name) const;
  bool hasColumn(const std::string& name) const;
};
CsvTable readCsvTable(const std::string& path);
CsvTable parseCsvText(const std::string& text, const std::string& pathForErrors);

// Strict number parsing of a table cell: false for empty or non-numeric text (trailing junk too), NaN and Inf.
bool parseNumber(const std::string& text, double& value);

struct JoinedValues {
  std::vector<std::string> keys;
  std::vector<double> truth, estimate;
  std::vector<std::string> unmatchedTruth, unmatchedEstimate;  // keys present on one side only
  std::vector<std::string> missing;  // keys on both sides where either value is empty or not a number
};
// One-to-one join by key: one column or several separated by commas ("furrow,tree"); whole numbers match in any
// spelling ("7" = "07" = "7.0"). Throws Input on a repeated key in either table or a missing column.
JoinedValues joinByKey(const CsvTable& truth, const CsvTable& estimate, const std::string& key,
                       const std::string& truthColumn, const std::string& estimateColumn);

struct AgreementMetrics {
  size_t n = 0;
  double meanTruth = 0, meanEstimate = 0;
  double rmse = 0;                // sqrt(mean (est - truth)^2), seed 002 Eq. 42
  double bias = 0;                // mean (est - truth)
  double r2Determination = 0;     // 1 - SS_res / SS_tot with SS_tot about the truth mean (can be negative)
  double r2Pearson = 0;           // squared Pearson correlation (what seed 002 Eq. 43 intends)
  double meanAbsPercentDiff = 0;  // mean |est - truth| / |truth| * 100 (seed 000's "mean abs. diff %")
  double eePercent = 0;           // |mean est - mean truth| / mean truth * 100, seed 002 Eq. 44
};
// Throws Usage when the sizes differ or n < 2, Processing when a truth value is 0 (percent differences undefined)
// or the truth has no variance (R² undefined).
AgreementMetrics agreement(const std::vector<double>& truth, const std::vector<double>& estimate);

struct PositionMatch {
  std::vector<std::pair<size_t, size_t>> pairs;  // (truth index, estimate index), by ascending distance
  std::vector<double> distancesM;                // per pair (XY)
  std::vector<size_t> missedTruth, falseEstimates;
  size_t truthCount = 0, estimateCount = 0;
  double detectionRate = 0;       // matched / truth count (seed 004's "plants detected")
  double falsePositiveRate = 0;   // unmatched estimates / truth count (seed 004 Table IV: 1 of 41 plants = 2.4 %)
  double falseDiscoveryRate = 0;  // unmatched estimates / estimate count
  double meanDistanceM = 0;
  double sdDistanceM = 0;  // population sd, so that rmse^2 = mean^2 + sd^2 as in seed 004's Table IV
  double rmseM = 0;
};
// One-to-one matching within maxDistanceM: all pairs closer than that, sorted by distance (ties: truth index, then
// estimate index), accepted greedily when both ends are free. Greedy, not Hungarian: it maximises nothing
// globally, but with plants spaced wider than maxDistanceM the two agree. Throws Usage on maxDistanceM <= 0 or an
// empty truth list.
PositionMatch matchPositions(const std::vector<Eigen::Vector2d>& truth, const std::vector<Eigen::Vector2d>& estimate,
                             double maxDistanceM);

}  // namespace cc
