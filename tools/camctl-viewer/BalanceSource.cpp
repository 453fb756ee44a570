#include "BalanceSource.h"

#include <algorithm>
#include <cmath>

#include "camctl/color/ColorSpace.h"
#include "camctl/color/CubeFile.h"
#include "common/CorrespondenceFiles.h"

namespace camctl::viewer {

osg::ref_ptr<osgCamCtl::ColorBalancePass> BalanceSource::fromCube(const std::string& file) {
  return pass(latticePairs(camctl::readCubeFile(file), kLatticeSamples));
}

osg::ref_ptr<osgCamCtl::ColorBalancePass> BalanceSource::fromColors(const std::string& file) {
  return pass(camctl::common::readColorsFile(file));
}

std::vector<camctl::ColorCorrespondence> BalanceSource::latticePairs(const camctl::ColorLut3d& lut,
                                                                     int samples) {
  const int count = std::min(samples, lut.size());
  auto nodeAt = [&](int i) {
    return static_cast<int>(std::lround(double(i) * (lut.size() - 1) / (count - 1)));
  };
  std::vector<camctl::ColorCorrespondence> pairs;
  for (int b = 0; b < count; ++b)
    for (int g = 0; g < count; ++g)
      for (int r = 0; r < count; ++r) {
        const int ri = nodeAt(r), gi = nodeAt(g), bi = nodeAt(b);
        const Eigen::Vector3d output =
            lut.node(ri, gi, bi).cast<double>().cwiseMax(0.0).cwiseMin(1.0);
        pairs.push_back({camctl::srgbToLab(lut.nodeInput(ri, gi, bi)), camctl::srgbToLab(output)});
      }
  return pairs;
}

osg::ref_ptr<osgCamCtl::ColorBalancePass> BalanceSource::pass(
    const std::vector<camctl::ColorCorrespondence>& pairs) {
  osg::ref_ptr<osgCamCtl::ColorBalancePass> balance = new osgCamCtl::ColorBalancePass;
  balance->setMode(osgCamCtl::ColorBalancePass::Lut3d, kLutSize);
  balance->setCorrespondences(pairs);
  return balance;
}

}  // namespace camctl::viewer
