#pragma once
// The command line of camctl-balance (issue 7 item 5), parsed with CLI11
// (common/CliApp.h) into a plain struct and validated completely before any file
// is read, so a bad argument costs nothing and is reported as one camctl::Error naming
// the option.
#include <string>

#include "camctl/color/RbfKernel.h"

namespace camctl::balance {

struct BalanceOptions {
  static constexpr int kDefaultSamples = 64;
  static constexpr int kMaxSamples = 4096;
  static constexpr int kDefaultLutSize = 33;
  static constexpr int kDefaultWindow = 7;
  static constexpr int kMaxWindow = 99;

  std::string input;   // SOURCE
  std::string output;  // -o OUT
  // Exactly one source of correspondences:
  std::string targetFile;     // --target TARGET and
  std::string pairsFile;      // --pairs PAIRS.csv: "sx,sy,tx,ty" pixel positions
  std::string colorsFile;     // --colors COLORS.csv: explicit sRGB or Lab color pairs
  std::string referenceFile;  // --reference REF: automatic sampling of a registered image
  std::string maskFile;       // --mask: where to sample the reference (non-black pixels)
  int samples = kDefaultSamples;
  int window = kDefaultWindow;  // --window: side of the averaged neighbourhood (odd)

  bool affine = false;         // --kernel affine: the Appendix A regression instead of RBF
  camctl::RbfKernel kernel;    // --kernel / --epsilon (default: adapted Shepard, Table 1 ε)
  double clusterRadius = 1.0;  // --cluster R (ΔE76; 0: no clustering)
  double blend = 1.0;
  bool gpu = false;
  std::string lutFile;            // --lut OUT.cube (alias --cube): export the baked LUT
  int lutSize = kDefaultLutSize;  // --lut-size N
  bool applyLut = false;          // --apply-lut: evaluate the image through the LUT
  bool help = false;

  bool usesPositions() const { return !pairsFile.empty(); }
  bool wantsLut() const { return applyLut || !lutFile.empty(); }

  // Throws camctl::Error("option '--blend': ...") etc. for anything malformed.
  static BalanceOptions parse(int argc, const char* const* argv);
  // The --help text (CLI11's, from the same definitions).
  static std::string usage();
};

}  // namespace camctl::balance
