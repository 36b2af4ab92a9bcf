#include <gtest/gtest.h>

#include <cmath>

#include "cropcloud/error.h"
#include "cropcloud/eval.h"

using namespace cc;

TEST(Csv, QuotedFieldsCrlfBomAndBlankLines) {
  const CsvTable t = parseCsvText("\xEF\xBB\xBFplot_id,height,note\r\n\"P1\",1.5,\"a, b\"\r\n\r\nP2 , 2.0 ,\"say \"\"hi\"\"\"\n"
                                  "P3,,\"two\nlines\"",
                                  "t.csv");
  ASSERT_EQ(t.header.size(), 3u);
  EXPECT_EQ(t.header[0], "plot_id");
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0][2], "a, b");
  EXPECT_EQ(t.rows[1][0], "P2");
  EXPECT_EQ(t.rows[1][2], "say \"hi\"");
  EXPECT_EQ(t.rows[2][1], "");
  EXPECT_EQ(t.rows[2][2], "two\nlines");
  EXPECT_EQ(t.column("HEIGHT"), 1u);
  EXPECT_THROW(t.column("width"), Error);
}

TEST(Csv, RejectsRaggedUnclosedAndEmpty) {
  EXPECT_THROW(parseCsvText("a,b\n1,2,3\n", "x"), Error);
  EXPECT_THROW(parseCsvText("a,b\n\"1,2\n", "x"), Error);
  EXPECT_THROW(parseCsvText("", "x"), Error);
  EXPECT_THROW(readCsvTable("/nonexistent/t.csv"), Error);
  double v;
  EXPECT_FALSE(parseNumber("1.5m", v));
  EXPECT_FALSE(parseNumber("nan", v));
  EXPECT_FALSE(parseNumber("", v));
  EXPECT_TRUE(parseNumber("-2.5e-1", v));
  EXPECT_DOUBLE_EQ(v, -0.25);
}

TEST(Eval, JoinByKeyReportsUnmatchedAndMissing) {
  const CsvTable truth = parseCsvText("id,h\nA,1\nB,2\nC,3\nD,4\n", "truth.csv");
  const CsvTable est = parseCsvText("h_est,id\n1.1,B\n2.2,A\n9,E\n,C\n3.9,D\n", "est.csv");
  const JoinedValues j = joinByKey(truth, est, "id", "h", "h_est");
  ASSERT_EQ(j.keys.size(), 3u);  // A, B, D (C has an empty estimate)
  EXPECT_EQ(j.keys[0], "A");
  EXPECT_DOUBLE_EQ(j.estimate[0], 2.2);  // joined by key, not by row order
  EXPECT_EQ(j.missing, std::vector<std::string>{"C"});
  EXPECT_EQ(j.unmatchedEstimate, std::vector<std::string>{"E"});
  EXPECT_TRUE(j.unmatchedTruth.empty());
  EXPECT_THROW(joinByKey(parseCsvText("id,h\nA,1\nA,2\n", "d"), est, "id", "h", "h_est"), Error);
  EXPECT_THROW(joinByKey(truth, est, "plot", "h", "h_est"), Error);
}

// Trees are identified by furrow and tree number together (seed 002); hand sheets write "07" or "7.0".
TEST(Eval, JoinBySeveralKeyColumnsAndNumberSpellings) {
  const CsvTable truth = parseCsvText("furrow,tree,height\n1,1,2.0\n1,2,2.5\n2,1,3.0\n2,07,3.5\n", "hand.csv");
  const CsvTable est = parseCsvText("tree,furrow,canopy_height\n1.0,2,3.1\n7,2,3.4\n2,1,2.4\n1,1,2.1\n3,1,9\n",
                                    "trees.csv");
  const JoinedValues j = joinByKey(truth, est, "furrow, tree", "height", "canopy_height");
  ASSERT_EQ(j.keys, (std::vector<std::string>{"1,1", "1,2", "2,1", "2,7"}));
  EXPECT_EQ(j.truth, (std::vector<double>{2.0, 2.5, 3.0, 3.5}));
  EXPECT_EQ(j.estimate, (std::vector<double>{2.1, 2.4, 3.1, 3.4}));
  EXPECT_EQ(j.unmatchedEstimate, std::vector<std::string>{"1,3"});
  // One column alone no longer identifies a row: a clear error naming the file.
  try {
    joinByKey(truth, est, "furrow", "height", "canopy_height");
    FAIL() << "a repeated key must throw";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("hand.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("appears twice"), std::string::npos) << e.what();
  }
  EXPECT_THROW(joinByKey(truth, est, "furrow,,tree", "height", "canopy_height"), Error);
  EXPECT_THROW(joinByKey(truth, est, "furrow,row", "height", "canopy_height"), Error);
}

// Hand computation: truth 1 2 3 4, estimate 1.5 1.5 3.5 4.5; errors 0.5 -0.5 0.5 0.5.
TEST(Eval, AgreementMetricsByHand) {
  const AgreementMetrics m = agreement({1, 2, 3, 4}, {1.5, 1.5, 3.5, 4.5});
  EXPECT_EQ(m.n, 4u);
  EXPECT_NEAR(m.rmse, 0.5, 1e-12);
  EXPECT_NEAR(m.bias, 0.25, 1e-12);
  // SS_tot = 5, SS_res = 1 -> 0.8
  EXPECT_NEAR(m.r2Determination, 0.8, 1e-12);
  // mean est 2.75; sxy = (-1.5)(-1.25) + (-0.5)(-1.25) + 0.5(0.75) + 1.5(1.75) = 5.5; syy = 6.75; r² = 30.25/33.75
  EXPECT_NEAR(m.r2Pearson, 30.25 / 33.75, 1e-12);
  // |e|/x: 0.5 + 0.25 + 1/6 + 0.125 = 1.041666 / 4 * 100
  EXPECT_NEAR(m.meanAbsPercentDiff, 100 * (0.5 + 0.25 + 1.0 / 6 + 0.125) / 4, 1e-10);
  EXPECT_NEAR(m.eePercent, 100 * 0.25 / 2.5, 1e-10);
  EXPECT_THROW(agreement({1}, {1}), Error);
  EXPECT_THROW(agreement({1, 2}, {1}), Error);
  EXPECT_THROW(agreement({0, 2}, {1, 2}), Error);
  EXPECT_THROW(agreement({2, 2}, {1, 2}), Error);
}

TEST(Eval, PositionMatchingOneToOne) {
  const std::vector<Eigen::Vector2d> truth = {{0, 0}, {1, 0}, {2, 0}, {3, 0}};
  // e0 near t0 (0.03), e1 between t1 and t2 but nearer t2 (0.04 from t2), e2 near t1 (0.05), e3 false, t3 missed.
  const std::vector<Eigen::Vector2d> est = {{0.03, 0}, {1.96, 0}, {1.0, 0.05}, {5, 5}};
  const PositionMatch m = matchPositions(truth, est, 0.1);
  ASSERT_EQ(m.pairs.size(), 3u);
  EXPECT_EQ(m.pairs[0], std::make_pair(size_t(0), size_t(0)));
  EXPECT_EQ(m.pairs[1], std::make_pair(size_t(2), size_t(1)));
  EXPECT_EQ(m.pairs[2], std::make_pair(size_t(1), size_t(2)));
  EXPECT_EQ(m.missedTruth, std::vector<size_t>{3});
  EXPECT_EQ(m.falseEstimates, std::vector<size_t>{3});
  EXPECT_DOUBLE_EQ(m.detectionRate, 0.75);
  EXPECT_DOUBLE_EQ(m.falsePositiveRate, 0.25);
  EXPECT_DOUBLE_EQ(m.falseDiscoveryRate, 0.25);
  EXPECT_NEAR(m.meanDistanceM, 0.04, 1e-9);
  EXPECT_NEAR(m.rmseM, std::sqrt((0.0009 + 0.0016 + 0.0025) / 3), 1e-9);
  EXPECT_NEAR(m.sdDistanceM, std::sqrt(0.01 * 0.01 * 2 / 3), 1e-9);  // deviations -0.01, 0, 0.01
  // An estimate can match one truth only: two estimates near one plant give one match and one false positive.
  const PositionMatch d = matchPositions({{0, 0}}, {{0.01, 0}, {0.02, 0}}, 0.1);
  EXPECT_EQ(d.pairs.size(), 1u);
  EXPECT_EQ(d.falseEstimates.size(), 1u);
  EXPECT_THROW(matchPositions(truth, est, 0), Error);
  EXPECT_THROW(matchPositions({}, est, 0.1), Error);
}
