#pragma once
// The color balance of camctl-viewer (F4): an osgCamCtl::ColorBalancePass (thesis ch. 5
// Algorithm 2) toward sparse color pairs (--balance-colors, camctl-balance's COLORS.csv
// reader) or toward a 3D LUT (--balance FILE.cube, core's .cube reader), whose look is
// carried over as the pairs of a coarse sub-lattice of its nodes (source: the node's
// input, target: its output). The pass runs in Lut3d mode: a few texture reads per pixel,
// whatever the number of pairs.
#include <string>
#include <vector>

#include <osg/ref_ptr>

#include "camctl/color/ColorCorrespondence.h"
#include "camctl/color/ColorLut3d.h"
#include "osgCamCtl/ColorBalancePass.h"

namespace camctl::viewer {

class BalanceSource {
 public:
  static constexpr int kLatticeSamples = 5;  // per axis: 125 pairs from a .cube
  static constexpr int kLutSize = 33;

  // Throws camctl::Error naming the file when it cannot be read or is malformed.
  static osg::ref_ptr<osgCamCtl::ColorBalancePass> fromCube(const std::string& file);
  static osg::ref_ptr<osgCamCtl::ColorBalancePass> fromColors(const std::string& file);
  // Lab pairs of every (size-1)/(samples-1)-th node of `lut` along each axis.
  static std::vector<camctl::ColorCorrespondence> latticePairs(const camctl::ColorLut3d& lut,
                                                               int samples);

 private:
  static osg::ref_ptr<osgCamCtl::ColorBalancePass> pass(
      const std::vector<camctl::ColorCorrespondence>& pairs);
};

}  // namespace camctl::viewer
