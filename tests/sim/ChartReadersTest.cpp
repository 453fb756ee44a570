// CGATS chart files (argyll-ref), Bradford D50 → D65 and darktable's wb_presets.json.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "camctl/Error.h"
#include "camctl/color/ColorSpace.h"
#include "camctl/sim/CgatsTable.h"
#include "camctl/sim/ChromaticAdaptation.h"
#include "camctl/sim/ColorChart.h"
#include "camctl/sim/WhiteBalancePresets.h"

namespace camctl {
namespace {

const std::string kRef = "/usr/share/color/argyll/ref/";
const std::string kPresets = "/usr/share/darktable/wb_presets.json";

// Expects a camctl::Error whose message contains every fragment.
template <typename F>
void expectError(F&& f, std::initializer_list<const char*> fragments) {
  try {
    f();
    ADD_FAILURE() << "no camctl::Error";
  } catch (const Error& error) {
    const std::string message = error.what();
    for (const char* fragment : fragments) {
      EXPECT_NE(message.find(fragment), std::string::npos) << message << " lacks " << fragment;
    }
  }
}

TEST(ChartReaders, ReadsTheRealColorChecker) {
  const ColorChart chart = ColorChart::read(kRef + "ColorChecker.cie");
  ASSERT_EQ(chart.size(), 24u);
  // Values as printed in the file (D50): A01 dark skin, D01 white, C04 yellow.
  const ChartPatch& darkSkin = chart.patch("A01");
  EXPECT_NEAR(darkSkin.labD50.x(), 37.99, 1e-9);
  EXPECT_NEAR(darkSkin.labD50.y(), 13.56, 1e-9);
  EXPECT_NEAR(darkSkin.labD50.z(), 14.06, 1e-9);
  EXPECT_NEAR(chart.patch("D01").labD50.x(), 96.54, 1e-9);
  EXPECT_NEAR(chart.patch("C04").labD50.z(), 79.82, 1e-9);
  EXPECT_EQ(chart.patch(0).id, "A01");
  EXPECT_EQ(chart.patch(23).id, "D06");
  // Bradford keeps neutrals neutral and L* unchanged for them.
  const Eigen::Vector3d white = chart.patch("D01").labD65;
  EXPECT_NEAR(white.x(), 96.54, 0.05);
  EXPECT_NEAR(white.y(), -0.43, 0.3);
  EXPECT_NEAR(white.z(), 1.19, 0.3);
  // Dark skin in D65 (Bradford): L unchanged to ~0.1, a/b shifted by a few tenths at most
  // (Lindbloom-style published D65 values: ≈ 37.9, 13.9, 14.6 ± 1).
  EXPECT_NEAR(darkSkin.labD65.x(), 37.99, 0.3);
  EXPECT_NEAR(darkSkin.labD65.y(), 13.56, 1.5);
  EXPECT_NEAR(darkSkin.labD65.z(), 14.06, 1.5);
}

TEST(ChartReaders, ReadsPassportAndSgFromXyzOrLab) {
  const ColorChart passport = ColorChart::read(kRef + "ColorCheckerPassport.cie");
  EXPECT_EQ(passport.size(), 50u);
  EXPECT_NEAR(passport.patch("A1").labD50.x(), 37.972545, 1e-9);
  // The SG's .ti2 has XYZ only (and quoted SAMPLE_LOCs): Lab is computed with the D50 white.
  const ColorChart sg = ColorChart::read(kRef + "ColorCheckerSG.ti2");
  EXPECT_EQ(sg.size(), 140u);
  EXPECT_EQ(sg.patch(0).id, "A01");
  const Eigen::Vector3d a01 = xyzD50ToLab(Eigen::Vector3d(0.882480, 0.875060, 0.676240));
  EXPECT_NEAR((sg.patch("A01").labD50 - a01).norm(), 0.0, 1e-9);
  EXPECT_NEAR(a01.x(), 94.9, 0.2);
}

TEST(ChartReaders, BradfordMapsWhiteToWhite) {
  const Eigen::Matrix3d m = bradfordAdaptation(d50White(), d65White());
  EXPECT_NEAR((m * d50White() - d65White()).norm(), 0.0, 1e-12);
  // Lindbloom's published D50 → D65 Bradford matrix, first row.
  EXPECT_NEAR(m(0, 0), 0.9555766, 2e-4);
  EXPECT_NEAR(m(0, 1), -0.0230393, 2e-4);
  EXPECT_NEAR(m(0, 2), 0.0631636, 2e-4);
  EXPECT_NEAR(adaptLabD50ToD65(Eigen::Vector3d(50, 0, 0)).tail<2>().norm(), 0.0, 1e-9);
}

TEST(ChartReaders, MalformedCgatsThrowsWithFileAndLine) {
  const std::string good =
      "CTI3\nNUMBER_OF_FIELDS 4\nBEGIN_DATA_FORMAT\nSAMPLE_ID LAB_L LAB_A LAB_B\n"
      "END_DATA_FORMAT\nNUMBER_OF_SETS 2\nBEGIN_DATA\nA1 50 1 2\nA2 60 -3 4\nEND_DATA\n";
  EXPECT_EQ(ColorChart::fromCgats(CgatsTable::parse(good, "good.cie")).size(), 2u);
  // Truncated inside the data block.
  expectError([&] { CgatsTable::parse(good.substr(0, good.find("A2")), "cut.cie"); },
              {"cut.cie:7", "END_DATA"});
  // A garbage number.
  std::string garbage = good;
  garbage.replace(garbage.find("-3"), 2, "x3");
  expectError([&] { ColorChart::fromCgats(CgatsTable::parse(garbage, "bad.cie")); },
              {"bad.cie:9", "LAB_A", "x3"});
  // A row with a missing value.
  std::string shortRow = good;
  shortRow.replace(shortRow.find("-3 4"), 4, "-3");
  expectError([&] { CgatsTable::parse(shortRow, "short.cie"); }, {"short.cie:9", "3 values"});
  // Missing color fields.
  const std::string noLab =
      "CTI3\nBEGIN_DATA_FORMAT\nSAMPLE_ID RGB_R\nEND_DATA_FORMAT\nBEGIN_DATA\nA1 5\nEND_DATA\n";
  expectError([&] { ColorChart::fromCgats(CgatsTable::parse(noLab, "nolab.cie")); },
              {"nolab.cie", "LAB_L"});
  // Count mismatch and empty input.
  std::string count = good;
  count.replace(count.find("SETS 2"), 6, "SETS 3");
  expectError([&] { CgatsTable::parse(count, "count.cie"); }, {"count.cie:6", "NUMBER_OF_SETS"});
  expectError([&] { CgatsTable::parse("", "empty.cie"); }, {"empty.cie"});
  expectError([] { ColorChart::read("/nonexistent/chart.cie"); }, {"/nonexistent/chart.cie"});
}

TEST(ChartReaders, ReadsDarktablePresets) {
  const WhiteBalancePresets presets = WhiteBalancePresets::read(kPresets);
  const std::vector<std::string> makers = presets.makers();
  EXPECT_GE(makers.size(), 10u);
  for (const char* maker : {"Canon", "Nikon", "Sony", "Fujifilm"}) {
    EXPECT_NE(std::find(makers.begin(), makers.end(), maker), makers.end()) << maker;
  }
  // Values as in the file: Canon PowerShot A630 Daylight = (1.831422, 1, 1.245671).
  const WhiteBalancePreset& daylight = presets.find("Canon", "PowerShot A630", "Daylight");
  EXPECT_NEAR(daylight.multipliers.x(), 1.831422, 1e-9);
  EXPECT_NEAR(daylight.multipliers.z(), 1.245671, 1e-9);
  EXPECT_GE(presets.presets("Canon", "PowerShot A630").size(), 5u);
  // Tunings are read ("tuning": -9 on the PowerShot G7 X).
  EXPECT_EQ(presets.find("Canon", "PowerShot G7 X", "Daylight", -9).tuning, -9);
  // Tungsten relative to Daylight: a blue cast (R down, B up), on a camera with both.
  const WhiteBalancePreset& tungsten = presets.find("Canon", "PowerShot A710 IS", "Tungsten");
  const Eigen::Vector3d rel =
      tungsten.relativeTo(presets.find("Canon", "PowerShot A710 IS", "Daylight"));
  EXPECT_LT(rel.x(), 1.0);
  EXPECT_GT(rel.z(), 1.0);
  EXPECT_DOUBLE_EQ(rel.y(), 1.0);
  expectError([&] { presets.find("Canon", "No Such Camera", "Daylight"); }, {"No Such Camera"});
}

TEST(ChartReaders, MalformedPresetsThrowWithFileAndLine) {
  const std::string good =
      "{\"version\": 1, \"wb_presets\": [\n{\"maker\": \"M\", \"models\": [\n"
      "{\"model\": \"X\", \"presets\": [\n{\"name\": \"Daylight\", \"channels\": [2, 1, 1.5, 0]}\n"
      "]}]}]}";
  EXPECT_EQ(WhiteBalancePresets::parse(good, "ok.json").all().size(), 1u);
  expectError([&] { WhiteBalancePresets::parse(good.substr(0, good.size() - 6), "cut.json"); },
              {"cut.json:", "truncated"});
  std::string garbage = good;
  garbage.replace(garbage.find("1.5"), 3, "1.x");
  expectError([&] { WhiteBalancePresets::parse(garbage, "garbage.json"); }, {"garbage.json:4"});
  std::string noChannels = good;
  noChannels.replace(noChannels.find("\"channels\""), 10, "\"chanels\"");
  expectError([&] { WhiteBalancePresets::parse(noChannels, "nochan.json"); },
              {"nochan.json:4", "channels"});
  std::string negative = good;
  negative.replace(negative.find("[2,"), 3, "[-2,");
  expectError([&] { WhiteBalancePresets::parse(negative, "neg.json"); },
              {"neg.json:4", "positive"});
  std::string noMaker = good;
  noMaker.replace(noMaker.find("\"maker\""), 7, "\"make\"");
  expectError([&] { WhiteBalancePresets::parse(noMaker, "nomaker.json"); },
              {"nomaker.json:2", "maker"});
  // A number's line, not that of the character after it, which the parser reads too.
  std::string badTuning = good;
  badTuning.replace(badTuning.find(", \"channels\""), 0, ", \"tuning\": 0.5\n");
  expectError([&] { WhiteBalancePresets::parse(badTuning, "tuning.json"); },
              {"tuning.json:4", "integer"});
  std::string badName = good;
  badName.replace(badName.find("\"Daylight\""), 10, "\n7");
  expectError([&] { WhiteBalancePresets::parse(badName, "name.json"); },
              {"name.json:5", "\"name\" must be a string, not a number"});
  expectError([] { WhiteBalancePresets::parse("{\"version\": 1}", "none.json"); },
              {"none.json:1", "wb_presets"});
}

// One case per corruption class of a CGATS file, each with the line and the problem.
TEST(ChartReaders, HostileCgatsIsNamedByClass) {
  const std::string head = "CTI3\nBEGIN_DATA_FORMAT\nID L\nEND_DATA_FORMAT\n";
  // Empty or blank: not a CGATS file at all.
  expectError([] { CgatsTable::parse("\n\n", "blank.cie"); },
              {"blank.cie:", "empty file: not a CGATS file"});
  // Truncated: the format block or a quoted string cut off.
  expectError([] { CgatsTable::parse("CTI3\nBEGIN_DATA_FORMAT\nID L\n", "cut.cie"); },
              {"cut.cie:2", "BEGIN_DATA_FORMAT without END_DATA_FORMAT"});
  expectError([&] { CgatsTable::parse(head + "BEGIN_DATA\n1 \"A1\n", "quote.cie"); },
              {"quote.cie:6", "unterminated quoted string"});
  // Out of order: data before any format.
  expectError([] { CgatsTable::parse("CTI3\nBEGIN_DATA\n1 2\nEND_DATA\n", "order.cie"); },
              {"order.cie:2", "BEGIN_DATA before any BEGIN_DATA_FORMAT"});
  expectError([&] { CgatsTable::parse(head, "nodata.cie"); },
              {"nodata.cie:", "no BEGIN_DATA … END_DATA block"});
  // Declared counts that disagree with the file (a huge one is only compared, never used).
  expectError(
      [&] {
        CgatsTable::parse("CTI3\nNUMBER_OF_FIELDS 99999999999\n" + head.substr(5), "fields.cie");
      },
      {"fields.cie:5", "NUMBER_OF_FIELDS is 99999999999 but the data format names 2"});
  expectError(
      [&] {
        CgatsTable::parse(head + "NUMBER_OF_SETS 18446744073709551615\nBEGIN_DATA\n1 2\nEND_DATA",
                          "sets.cie");
      },
      {"sets.cie:5", "NUMBER_OF_SETS is 18446744073709551615 but the data block holds 1 rows"});
  // Negative, overflowing or non-numeric counts.
  for (const char* count : {"-1", "18446744073709551616", "2x", "1 2"}) {
    expectError([&] { CgatsTable::parse("CTI3\nNUMBER_OF_SETS " + std::string(count), "n.cie"); },
                {"n.cie:2", "NUMBER_OF_SETS needs one non-negative integer"});
  }
  // NaN, infinite and overflowing values are not numbers; unknown fields are named.
  const CgatsTable table =
      CgatsTable::parse(head + "BEGIN_DATA\n1 nan\n2 inf\n3 1e999\n4 -0.5\nEND_DATA\n", "v.cie");
  for (std::size_t row = 0; row < 3; ++row)
    expectError([&] { table.number(row, "L"); }, {"v.cie:", "L is \"", "not a finite number"});
  expectError([&] { table.number(2, "L"); }, {"v.cie:8", "\"1e999\""});
  EXPECT_EQ(table.number(3, "L"), -0.5);
  expectError([&] { table.number(0, "LAB_L"); }, {"v.cie", "the data format has no field LAB_L"});
}

// One case per corruption class of wb_presets.json.
TEST(ChartReaders, HostilePresetsAreNamedByClass) {
  const auto presets = [](const std::string& channels) {
    return "{\"version\": 1, \"wb_presets\": [{\"maker\": \"M\", \"models\": [{\"model\": \"X\",\n"
           "\"presets\": [{\"name\": \"D\",\n\"channels\": " +
           channels + "}]}]}]}";
  };
  EXPECT_EQ(WhiteBalancePresets::parse(presets("[2, 1, 1.5]"), "ok.json").all().size(), 1u);
  expectError([] { WhiteBalancePresets::parse("", "empty.json"); },
              {"empty.json:1", "truncated JSON"});
  // A number beyond the double range: nlohmann's out_of_range, reported as bad JSON.
  expectError([&] { WhiteBalancePresets::parse(presets("[1e999, 1, 1]"), "big.json"); },
              {"big.json:3", "invalid JSON: number overflow parsing '1e999'"});
  expectError([&] { WhiteBalancePresets::parse(presets("[0, 1, 1]"), "zero.json"); },
              {"zero.json:3", "a white-balance multiplier must be a positive number"});
  expectError([&] { WhiteBalancePresets::parse(presets("[1, \"1\", 1]"), "type.json"); },
              {"type.json:3", "must be a positive number"});
  expectError([&] { WhiteBalancePresets::parse(presets("\"2 1 1\""), "str.json"); },
              {"str.json:3", "\"channels\" must be an array, not a string"});
  expectError([&] { WhiteBalancePresets::parse(presets("[2, 1]"), "short.json"); },
              {"short.json:3", "needs at least the R, G and B multipliers"});
  expectError([] { WhiteBalancePresets::parse("[1, 2]", "array.json"); },
              {"array.json:1", "the document must be an object"});
  expectError([] { WhiteBalancePresets::parse("{\"wb_presets\": [7]}", "maker.json"); },
              {"maker.json:1", "a maker entry must be an object"});
  expectError([] { WhiteBalancePresets::parse("{\"wb_presets\": []}", "none.json"); },
              {"none.json:1", "the file holds no presets"});
}

}  // namespace
}  // namespace camctl
