// MarkerCard::parse (card.json) on hostile text: one test per corruption class, each
// naming the field and the problem.
#include "common/MarkerCard.h"

#include <gtest/gtest.h>

#include <string>

#include "camctl/Error.h"

namespace {

using camctl::common::MarkerCard;

// A valid card: one tag and four samples; `replace` swaps the first `from` for `to`.
std::string card(const std::string& from = "", const std::string& to = "") {
  std::string text = R"({"format": "camctl-marker-card", "version": 1, "image": "card.png",
 "size_m": [0.2, 0.1], "pixels_per_metre": 5000, "tag_family": "tag36h11",
 "tags": [{"id": 3, "size_m": 0.04,
           "corners_m": [[-0.09, -0.02], [-0.05, -0.02], [-0.05, 0.02], [-0.09, 0.02]]}],
 "sample_window": 7,
 "samples": [{"id": 0, "position_m": [0.0, 0.0], "srgb": [10, 20, 30], "region": "patch"},
             {"id": 1, "position_m": [0.02, 0.0], "srgb": [40, 50, 60]},
             {"id": 2, "position_m": [0.04, 0.0], "srgb": [70, 80, 90]},
             {"id": 3, "position_m": [0.06, 0.0], "srgb": [100, 110, 120]}]})";
  if (!from.empty()) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}

std::string errorOf(const std::string& text) {
  try {
    MarkerCard::parse(text, "dir/card.json");
  } catch (const camctl::Error& e) {
    return e.what();
  }
  return "<accepted>";
}

const std::string kCard = "card 'dir/card.json': ";

}  // namespace

TEST(MarkerCard, ParsesAValidCardFromMemory) {
  const MarkerCard parsed = MarkerCard::parse(card(), "dir/card.json");
  EXPECT_EQ(parsed.path(), "dir/card.json");
  EXPECT_EQ(parsed.imagePath(), "dir/card.png");
  ASSERT_EQ(parsed.tags().size(), 1u);
  EXPECT_EQ(parsed.tags()[0].id, 3);
  EXPECT_EQ(parsed.samples().size(), 4u);
  EXPECT_EQ(parsed.samples()[0].region, "patch");
}

TEST(MarkerCard, EmptyAndTruncatedTextAreSyntaxErrors) {
  EXPECT_EQ(errorOf("").rfind(kCard + "parse error at line 1, column 1:", 0), 0u) << errorOf("");
  const std::string cut = card().substr(0, 120);
  EXPECT_EQ(errorOf(cut).rfind(kCard + "parse error at line 2", 0), 0u) << errorOf(cut);
  EXPECT_EQ(errorOf("[1, 2]"), kCard + "the document must be a JSON object");
}

TEST(MarkerCard, WrongFormatAndVersionAreNamed) {
  EXPECT_EQ(errorOf(card("camctl-marker-card", "other")),
            kCard + "at format: format must be \"camctl-marker-card\", not \"other\"");
  EXPECT_EQ(errorOf(card("\"version\": 1", "\"version\": 2")),
            kCard + "at version: unsupported version 2.000000");
  EXPECT_EQ(errorOf(card("\"version\": 1", "\"version\": 1.5")),
            kCard + "at version: version must be an integer");
}

TEST(MarkerCard, MissingFieldsAndWrongTypesAreNamed) {
  EXPECT_EQ(errorOf(card("\"image\": \"card.png\",")), kCard + "missing \"image\"");
  EXPECT_EQ(errorOf(card("\"sample_window\": 7", "\"sample_window\": \"7\"")),
            kCard + "at sample_window: \"sample_window\" must be number, not string");
  EXPECT_EQ(errorOf(card("\"tags\": [{\"id\": 3,", "\"tags\": 5, \"x\": [{\"id\": 3,")),
            kCard + "at tags: \"tags\" must be array, not number");
  EXPECT_EQ(errorOf(card("\"srgb\": [10, 20, 30]", "\"srgb\": [10, 20]")),
            kCard + "at samples[0].srgb: srgb must be an array of 3 numbers");
  EXPECT_EQ(errorOf(card("\"srgb\": [10, 20, 30]", "\"srgb\": [10, \"20\", 30]")),
            kCard + "at samples[0].srgb[1]: srgb must be a finite number");
  EXPECT_EQ(errorOf(card("{\"id\": 3, \"size_m\"", "7, {\"id\": 3, \"size_m\"")),
            kCard + "at tags[0]: each tag must be an object");
}

TEST(MarkerCard, NegativeHugeAndOverflowingNumbersAreNamed) {
  EXPECT_EQ(errorOf(card("\"pixels_per_metre\": 5000", "\"pixels_per_metre\": -5")),
            kCard + "at pixels_per_metre: pixels_per_metre must be positive");
  EXPECT_EQ(errorOf(card("\"size_m\": [0.2, 0.1]", "\"size_m\": [0.2, 1e300]")),
            kCard + "at size_m: size_m must be two positive sizes in metres (below 10 m)");
  // Beyond the double range: nlohmann's out_of_range error, reported as bad JSON.
  EXPECT_EQ(errorOf(card("\"pixels_per_metre\": 5000", "\"pixels_per_metre\": 1e999")),
            kCard + "number overflow parsing '1e999'");
  EXPECT_EQ(errorOf(card("{\"id\": 3,", "{\"id\": 3e15,")),
            kCard + "at tags[0].id: tag id must be an integer");
  EXPECT_EQ(errorOf(card("\"sample_window\": 7", "\"sample_window\": 8")),
            kCard + "at sample_window: sample_window must be an odd number of pixels in [1, 63]");
}

TEST(MarkerCard, OutOfRangeIdsPositionsAndDuplicatesAreNamed) {
  EXPECT_EQ(errorOf(card("{\"id\": 3,", "{\"id\": 587,")),
            kCard + "at tags[0].id: tag36h11 ids are 0–586");
  EXPECT_EQ(errorOf(card("\"position_m\": [0.06, 0.0]", "\"position_m\": [0.5, 0.0]")),
            kCard + "at samples[3].position_m: sample position lies outside the card");
  EXPECT_EQ(errorOf(card("[-0.09, -0.02], [-0.05, -0.02]", "[-0.09, -0.02], [-0.04, -0.02]")),
            kCard + "at tags[0].corners_m: tag corners do not form a square of side size_m");
  EXPECT_EQ(errorOf(card("{\"id\": 3, \"position_m\"", "{\"id\": 2, \"position_m\"")),
            kCard + "at samples[3].id: duplicate sample id 2");
  EXPECT_EQ(errorOf(card("\"srgb\": [100, 110, 120]", "\"srgb\": [100, 110, 256]")),
            kCard + "at samples[3].srgb: srgb components must lie in [0, 255]");
  EXPECT_EQ(
      errorOf(card(
          ",\n             {\"id\": 3, \"position_m\": [0.06, 0.0], \"srgb\": [100, 110, 120]}")),
      kCard + "at samples: the card needs at least 4 color samples, it has 3");
}
