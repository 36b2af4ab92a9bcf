#include "fuzz/corrupt_corpus.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>

#include "core/las_builder.h"

namespace cc::test {
namespace {

std::vector<uint8_t> valid() {
  return buildLas(smallPf1(10));
}

std::vector<uint8_t> withVlr(uint16_t payload) {
  LasSpec s = smallPf1(10);
  s.vlrs.push_back({"test_vlr", 1, std::vector<uint8_t>(payload, 7)});
  return buildLas(s);
}

std::vector<uint8_t> las14WithEvlr() {
  LasSpec s = smallPf1(10);
  s.minor = 4;
  s.evlrs.push_back({"test_evlr", 1, std::vector<uint8_t>(100, 3)});
  return buildLas(s);
}

std::vector<uint8_t> truncated(std::vector<uint8_t> b, size_t keep) {
  b.resize(std::min(keep, b.size()));
  return b;
}

template <class T>
std::vector<uint8_t> patched(std::vector<uint8_t> b, size_t at, T v) {
  poke<T>(b, at, v);
  return b;
}

std::vector<uint8_t> text(const std::string& s) {
  return {s.begin(), s.end()};
}

}  // namespace

std::vector<CorruptCase> corruptLasCases() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::mt19937 rng(2024);
  std::vector<uint8_t> noise(3000);
  for (auto& x : noise) x = static_cast<uint8_t>(rng());
  std::vector<uint8_t> noisyLasf = noise;
  std::copy_n("LASF", 4, noisyLasf.begin());

  LasSpec extraTooLong = smallPf1(3);
  {
    const auto d = extraDescriptor("too_long", 10, 0);  // a double in a 28-byte pf1 record: no room
    extraTooLong.vlrs.push_back({"LASF_Spec", 4, d});
  }
  LasSpec extraNanScale = smallPf1(3);
  extraNanScale.recordLength = 30;
  {
    std::vector<uint8_t> pts;
    for (size_t i = 0; i < 3; ++i) {
      pts.insert(pts.end(), extraNanScale.points.begin() + 28 * i, extraNanScale.points.begin() + 28 * (i + 1));
      pts.push_back(1), pts.push_back(2);
    }
    extraNanScale.points = pts;
    extraNanScale.vlrs.push_back({"LASF_Spec", 4, extraDescriptor("bad", 3, 8, nan)});
  }
  LasSpec lazVlr = smallPf1(10);
  lazVlr.vlrs.push_back({"laszip encoded", 22204, std::vector<uint8_t>(34, 0)});

  return {
      {"las_empty.las", {}, "empty"},
      {"las_random_bytes.las", noise, "signature"},
      {"las_random_after_signature.las", noisyLasf, ""},
      {"las_truncated_header.las", truncated(valid(), 100), "shorter than a LAS header"},
      {"las_truncated_in_vlrs.las", truncated(withVlr(200), 227 + 54 + 50), "past the end"},
      {"las_truncated_in_points.las", truncated(valid(), valid().size() - 13), "header claims 10 points"},
      {"las_huge_point_count.las", patched<uint64_t>(las14WithEvlr(), 247, 1000000000000ull),
       "header claims 1000000000000 points"},
      {"las_huge_legacy_count.las", patched<uint32_t>(valid(), 107, 4000000000u), "header claims 4000000000 points"},
      {"las_point_offset_past_eof.las", patched<uint32_t>(valid(), 96, 1000000000u), "point-data offset"},
      {"las_point_offset_in_header.las", patched<uint32_t>(valid(), 96, 100u), "inside the"},
      {"las_record_too_short.las", patched<uint16_t>(valid(), 105, 20), "shorter than the 28 bytes"},
      {"las_unknown_point_format.las", patched<uint8_t>(valid(), 104, 11), "unknown point format 11"},
      {"las_bad_version_major.las", patched<uint8_t>(valid(), 24, 2), "unsupported LAS version 2.2"},
      {"las_bad_version_minor.las", patched<uint8_t>(valid(), 25, 9), "unsupported LAS version 1.9"},
      {"las_header_size_too_small.las", patched<uint16_t>(valid(), 94, 100), "header size 100"},
      {"las_header_size_past_eof.las", patched<uint16_t>(truncated(valid(), 300), 94, 60000), "header size"},
      {"las_zero_scale.las", patched<double>(valid(), 131, 0.0), "x scale factor is 0"},
      {"las_nan_scale.las", patched<double>(valid(), 139, nan), "y scale factor is nan"},
      {"las_inf_scale.las", patched<double>(valid(), 147, inf), "z scale factor is inf"},
      {"las_nan_offset.las", patched<double>(valid(), 155, nan), "x offset is nan"},
      {"las_vlr_length_past_eof.las", patched<uint16_t>(withVlr(20), 227 + 20, 60000), "past the end"},
      {"las_vlr_past_point_data.las", patched<uint16_t>(withVlr(20), 227 + 20, 200), "past the point-data offset"},
      {"las_vlr_count_huge.las", patched<uint32_t>(valid(), 100, 1000000u), "VLRs but only"},
      {"las_evlr_offset_past_eof.las", patched<uint64_t>(las14WithEvlr(), 235, 1ull << 40), "first EVLR offset"},
      {"las_evlr_length_past_eof.las",
       patched<uint64_t>(las14WithEvlr(), las14WithEvlr().size() - 100 - 60 + 20, 1ull << 50), "EVLR 0"},
      {"las_evlr_count_huge.las", patched<uint32_t>(las14WithEvlr(), 243, 4000000000u), "EVLRs but only"},
      {"las_laz_bit_set.las", patched<uint8_t>(valid(), 104, 0x81), "LAZ-compressed"},
      {"las_laszip_vlr.las", buildLas(lazVlr), "LAZ-compressed"},
      {"las_extra_bytes_too_long.las", buildLas(extraTooLong), "extra-bytes descriptor 0"},
      {"las_extra_bytes_nan_scale.las", buildLas(extraNanScale), "extra-bytes field 'bad'"},
  };
}

std::vector<CorruptCase> corruptAsciiCases() {
  return {
      {"ascii_non_numeric.xyz", text("1.0 2.0 3.0\n4.0 five 6.0\n7.0 8.0 9.0\n"), ""},
      {"ascii_ragged_rows.xyz", text("1.0 2.0 3.0\n4.0 5.0\n7.0 8.0 9.0 10.0 11.0\n"), ""},
      {"ascii_nan_only.xyz", text("nan nan nan\nnan nan nan\ninf 1 2\n"), ""},
      {"ascii_empty.csv", {}, ""},
      {"ascii_header_only.csv", text("x,y,z,intensity\n"), ""},
  };
}

std::vector<std::string> writeCorruptCorpus(const std::string& dir) {
  std::filesystem::create_directories(dir);
  std::vector<std::string> paths;
  for (const auto& group : {corruptLasCases(), corruptAsciiCases()})
    for (const auto& c : group) {
      const std::string p = (std::filesystem::path(dir) / c.fileName).string();
      writeBytes(p, c.bytes);
      paths.push_back(p);
    }
  return paths;
}

std::vector<CorruptCase> validSeeds() {
  std::vector<CorruptCase> out;
  out.push_back({"seed_pf1.las", valid(), ""});
  LasSpec s14 = smallPf1(4);
  s14.minor = 4;
  s14.evlrs.push_back({"LASF_Projection", 2112, text("PROJCS[\"x\"]")});
  out.push_back({"seed_14_evlr.las", buildLas(s14), ""});
  LasSpec extra = smallPf1(3);
  extra.recordLength = 30;
  std::vector<uint8_t> pts;
  for (size_t i = 0; i < 3; ++i) {
    pts.insert(pts.end(), extra.points.begin() + 28 * i, extra.points.begin() + 28 * (i + 1));
    pts.push_back(1), pts.push_back(2);
  }
  extra.points = pts;
  extra.vlrs.push_back({"LASF_Spec", 4, extraDescriptor("v", 3, 8 | 16, 0.5, 10)});
  out.push_back({"seed_extra.las", buildLas(extra), ""});
  LasSpec v10 = smallPf1(2);
  v10.minor = 0;
  v10.ccddGap = true;
  out.push_back({"seed_10.las", buildLas(v10), ""});
  out.push_back({"seed.xyz", text("500000.1 5000000.2 10.5\n500001.1 5000001.2 11.5\n"), ""});
  out.push_back({"seed.csv", text("x,y,z,intensity,classification\n1,2,3,100,2\n4,5,6,200,1\n"), ""});
  return out;
}

}  // namespace cc::test
