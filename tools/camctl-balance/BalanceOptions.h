#pragma once
// The command line of camctl-balance, parsed into a plain struct and validated completely
// before any file is read, so a bad argument costs nothing and is reported as one
// camctl::Error naming the option (the conventions of camctl-view's ViewOptions).
#include <optional>
#include <string>

#include "camctl/color/RbfKernel.h"

namespace camctl::balance {

struct BalanceOptions {
  static constexpr int kDefaultSamples = 64;
  static constexpr int kMaxSamples = 4096;
  static constexpr int kDefaultLutSize = 33;

  std::string input;
  std::string output;
  // Exactly one source of correspondences.
  std::string pairsFile;      // --pairs: "sr,sg,sb,tr,tg,tb" lines, sRGB 0-255
  std::string referenceFile;  // --reference: an image of the same scene with the wanted look
  std::string maskFile;       // --mask: where to sample the reference (non-black pixels)
  int samples = kDefaultSamples;
  camctl::RbfKernel kernel;  // --kernel / --epsilon (default: adapted Shepard, Table 1 ε)
  double blend = 1.0;
  bool gpu = false;
  std::optional<int> lutSize;  // --lut N: apply through an N³ LUT
  std::string cubeFile;        // --cube: export the baked LUT
  bool help = false;

  // The LUT size used for --lut and --cube (--cube alone bakes kDefaultLutSize³).
  int effectiveLutSize() const { return lutSize.value_or(kDefaultLutSize); }

  // Throws camctl::Error("option '--blend': ...") etc. for anything malformed.
  static BalanceOptions parse(int argc, const char* const* argv);
  static const char* usage();
};

}  // namespace camctl::balance
