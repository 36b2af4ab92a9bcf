// cropcloud-cli evaluate --truth T.csv --estimate E.csv --key COL --truth-column C --estimate-column C [--json]
// cropcloud-cli evaluate --positions --truth T.csv --estimate E.csv --max-distance 0.1 [--json]
// Agreement with hand measurements (seed 002's RMSE, R², Ee; both R² definitions, labelled) joined by key, or
// seed 004's plant-position matching (x,y columns, original frame). Prints text or one JSON object on stdout.
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/common.h"
#include "cli/csv_out.h"
#include "cropcloud/eval.h"

namespace cc::cli {

namespace {

std::vector<Eigen::Vector2d> positionsOf(const CsvTable& t) {
  const size_t cx = t.column("x"), cy = t.column("y");
  std::vector<Eigen::Vector2d> out;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    double x, y;
    if (!parseNumber(t.rows[r][cx], x) || !parseNumber(t.rows[r][cy], y))
      throwInput(t.path, "row " + std::to_string(r + 2) + ": x or y is not a number");
    out.emplace_back(x, y);
  }
  return out;
}

nlohmann::json keyList(const std::vector<std::string>& k) { return nlohmann::json(k); }

}  // namespace

void addEvaluate(CLI::App& app, Runner& run) {
  auto* cmd = app.add_subcommand("evaluate", "Compare estimates with hand measurements or true plant positions");
  struct Opts {
    std::string truth, estimate, key, truthColumn, estimateColumn;
    bool positions = false, json = false;
    double maxDistance = 0.1;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("--truth", o->truth, "CSV of reference values (hand measurements, total station)")->required();
  cmd->add_option("--estimate", o->estimate, "CSV of estimates (a cropcloud table)")->required();
  cmd->add_option("--key", o->key, "Column(s) joining the two tables: plot_id, or furrow,tree for several");
  cmd->add_option("--truth-column", o->truthColumn, "Reference value column");
  cmd->add_option("--estimate-column", o->estimateColumn, "Estimate value column");
  cmd->add_flag("--positions", o->positions, "Match x,y positions one-to-one instead (seed 004)");
  cmd->add_option("--max-distance", o->maxDistance, "Largest distance of a position match, m")->capture_default_str();
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([&run, o] {
    run = [o] {
      const CsvTable truth = readCsvTable(o->truth), est = readCsvTable(o->estimate);
      nlohmann::json j;
      if (o->positions) {
        const PositionMatch m = matchPositions(positionsOf(truth), positionsOf(est), o->maxDistance);
        j = {{"truth_count", m.truthCount},
             {"estimate_count", m.estimateCount},
             {"matched", m.pairs.size()},
             {"detection_rate", m.detectionRate},
             {"false_positive_rate_per_truth", m.falsePositiveRate},
             {"false_positive_rate_per_estimate", m.falseDiscoveryRate},
             {"mean_distance_m", m.meanDistanceM},
             {"sd_distance_m", m.sdDistanceM},
             {"rmse_m", m.rmseM},
             {"max_distance_m", o->maxDistance}};
        if (!o->json) {
          std::cout << "matched:             " << m.pairs.size() << " of " << m.truthCount << " true ("
                    << m.estimateCount << " estimates, within " << o->maxDistance << " m)\n"
                    << "detection rate:      " << num(100 * m.detectionRate, 1) << " %\n"
                    << "false positives:     " << num(100 * m.falsePositiveRate, 1) << " % of true plants ("
                    << num(100 * m.falseDiscoveryRate, 1) << " % of estimates)\n"
                    << "mean distance:       " << num(m.meanDistanceM) << " m\n"
                    << "sd distance:         " << num(m.sdDistanceM) << " m\n"
                    << "rmse:                " << num(m.rmseM) << " m\n";
          return kOk;
        }
      } else {
        if (o->key.empty() || o->truthColumn.empty() || o->estimateColumn.empty())
          throwUsage("evaluate", "--key, --truth-column and --estimate-column are required (or use --positions)");
        const JoinedValues jv = joinByKey(truth, est, o->key, o->truthColumn, o->estimateColumn);
        const AgreementMetrics a = agreement(jv.truth, jv.estimate);
        j = {{"n", a.n},
             {"mean_truth", a.meanTruth},
             {"mean_estimate", a.meanEstimate},
             {"rmse", a.rmse},
             {"bias", a.bias},
             {"r2_determination", a.r2Determination},
             {"r2_pearson", a.r2Pearson},
             {"mean_abs_percent_diff", a.meanAbsPercentDiff},
             {"ee_percent", a.eePercent},
             {"unmatched_truth", keyList(jv.unmatchedTruth)},
             {"unmatched_estimate", keyList(jv.unmatchedEstimate)},
             {"missing_values", keyList(jv.missing)}};
        if (!o->json) {
          std::cout << "matched keys:        " << a.n << "\n"
                    << "mean truth/estimate: " << num(a.meanTruth) << " / " << num(a.meanEstimate) << "\n"
                    << "rmse:                " << num(a.rmse) << "\n"
                    << "bias (est - truth):  " << num(a.bias) << "\n"
                    << "R2 (determination):  " << num(a.r2Determination) << "\n"
                    << "R2 (Pearson r^2):    " << num(a.r2Pearson) << "\n"
                    << "mean abs % diff:     " << num(a.meanAbsPercentDiff, 2) << " %\n"
                    << "Ee:                  " << num(a.eePercent, 3) << " %\n";
          auto list = [](const char* what, const std::vector<std::string>& k) {
            if (k.empty()) return;
            std::cout << what << " (" << k.size() << "):";
            for (size_t i = 0; i < k.size() && i < 20; ++i) std::cout << " " << k[i];
            if (k.size() > 20) std::cout << " ...";
            std::cout << "\n";
          };
          list("unmatched truth keys", jv.unmatchedTruth);
          list("unmatched estimate keys", jv.unmatchedEstimate);
          list("keys without a number", jv.missing);
          return kOk;
        }
      }
      std::cout << j.dump(2) << "\n";
      return kOk;
    };
  });
}

}  // namespace cc::cli
