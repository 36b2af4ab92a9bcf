// The local ground model with its defaults on every real airborne file of ../shared/data/real that carries the
// provider's ground classes (skipped when the folder is absent). The truth is the provider's, not ours: recall =
// share of their class-2 points called ground; specificity = share of the points more than 1 m above a TIN of
// their class-2 points (the same reference as bench_ground_real) kept off the ground. Issue 14 asks for recall
// >= 0.95 at specificity >= 0.99 on each file.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/test_util.h"
#include "cropcloud/ground.h"
#include "cropcloud/io.h"
#include "ground_truth_tin.h"

namespace cc {
namespace {

struct RealAls {
  const char* path;
  double unitsPerMetre;  // the READMEs: Autzen and the PDAL crop are in (US survey) feet, the others in metres
};

constexpr RealAls kFiles[] = {{"lidr-megaplot/Megaplot.las", 1},
                              {"lidr-mixedconifer/MixedConifer.las", 1},
                              {"lidr-topography/Topography.las", 1},
                              {"chablais3-forest-inventory/las_chablais3.las", 1},
                              {"autzen-als/autzen_trim.las", 3.2808},
                              {"autzen-als/autzen_trim_7.las", 3.2808},
                              {"pdal-4_6-crop/4_6_crop.las", 3.2808}};

TEST(GroundReal, LocalGroundFindsTheProvidersGroundOnEveryAlsFile) {
  CC_REQUIRE_SHARED(dir, "real");
  for (const RealAls& f : kFiles) {
    SCOPED_TRACE(f.path);
    const std::string path = dir + "/" + f.path;
    ASSERT_TRUE(std::filesystem::exists(path));
    const Map m = readMap(path);
    ASSERT_TRUE(m.hasClassification());
    const bench::GroundTin tin = bench::class2Tin(m);
    const GroundModel g = fitLocalGround(m, allIndices(m));
    const bench::GroundScore s = bench::scoreGround(m, g.isGround, tin, f.unitsPerMetre);
    // Enough of both kinds for the shares to mean something.
    EXPECT_GT(s.class2, 5000u);
    EXPECT_GT(s.above, 10000u);
    EXPECT_GE(s.recall, 0.95) << "specificity " << s.specificity;
    EXPECT_GE(s.specificity, 0.99) << "recall " << s.recall;
  }
}

// The same file in other units gives the same labels (the model is scale-free): Autzen in metres instead of feet.
TEST(GroundReal, AutzenInMetresGetsTheLabelsItGetsInFeet) {
  CC_REQUIRE_SHARED(dir, "real/autzen-als");
  const Map feet = readMap(dir + "/autzen_trim.las");
  Map metres = feet;
  for (auto& p : metres.points) p /= 3.2808f;
  const GroundModel gf = fitLocalGround(feet, allIndices(feet)), gm = fitLocalGround(metres, allIndices(metres));
  size_t same = 0;
  for (size_t i = 0; i < feet.size(); ++i) same += gf.isGround[i] == gm.isGround[i];
  EXPECT_GT(same, 0.995 * feet.size());
}

}  // namespace
}  // namespace cc
