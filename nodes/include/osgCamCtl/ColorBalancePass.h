#pragma once
// ColorBalancePass: a post-process group that balances the colors of its children toward
// sparse color references (thesis ch. 5 §3, Algorithm 2). The children are rendered into
// a texture of the culling camera's viewport size (re-allocated when the viewport
// changes); a full-screen quad then draws that texture into the camera's target through a
// fragment shader that
//   - Field mode: converts each pixel to CIE Lab (D65), evaluates the normalized-RBF
//     transfer field of ch. 5 eq. 8 with the reference centres c_i and weights w_i read
//     from a float data texture, moves the color by blend · v(e) (ch. 5 §4.2) and converts
//     back to sRGB (Algorithm 2); any number of references (256 per data-texture row);
//   - Lut3d mode: looks the color up in the field baked into an N³ camctl::ColorLut3d held
//     in a float (RGB32F) 3D texture (bakeLut: ColorLut3d::bake, node-sampled, rebaked
//     when the references change), interpolated tetrahedrally like ColorLut3d::lookup and
//     ffmpeg's lut3d, and blends along the field in Lab for blend < 1. The default N = 65
//     keeps the LUT within max ΔE2000 0.5 of the direct field (bench_color: 0.20 at 65³ vs
//     0.57 at 33³ for a 50-reference Shepard field; the least-squares ColorLut3d::fit of
//     33³ reaches 0.48 but samples the transform on the same 65³ lattice and then solves,
//     so it costs more than the 65³ bake it would replace).
// The weights are solved on the CPU (camctl::ColorField) whenever the references change;
// they may change every frame: the data image is rewritten in place (dirtied, no new
// allocation while the reference count fits its capacity).
//
//   auto balance = new osgCamCtl::ColorBalancePass;
//   balance->setCorrespondences(pairs);   // std::vector<camctl::ColorCorrespondence>, Lab
//   balance->setBlend(0.5f);
//   balance->addChild(scene);
//   viewer.setSceneData(balance);
//
// An empty correspondence set is the identity field: the pass then copies its children
// unchanged. The output is color only (the depth of the children is not forwarded).
#include <span>
#include <vector>

#include <osg/Camera>
#include <osg/Geode>
#include <osg/Group>
#include <osg/Image>
#include <osg/Texture2D>
#include <osg/Texture3D>
#include <osg/Uniform>

#include "camctl/color/ColorCorrespondence.h"
#include "camctl/color/ColorField.h"
#include "camctl/color/ColorLut3d.h"
#include "camctl/color/RbfKernel.h"

namespace osgCamCtl {

class ColorBalancePass : public osg::Group {
 public:
  enum Mode { Field, Lut3d };
  static constexpr int kDefaultLutSize = 65;
  // References per row of the data texture (one texel row of centres, one of weights).
  static constexpr int kReferencesPerRow = 256;

  ColorBalancePass();
  ColorBalancePass(const ColorBalancePass& other,
                   const osg::CopyOp& copyop = osg::CopyOp::SHALLOW_COPY);
  META_Node(osgCamCtl, ColorBalancePass);

  // --- references --------------------------------------------------------------------
  // Source -> target pairs in CIE Lab. Builds a camctl::ColorField with the current
  // kernel and cluster radius and uploads its centres and weights. An empty set gives the
  // identity. Throws camctl::Error (and keeps the previous field) for a non-finite color
  // or a failed solve.
  void setCorrespondences(std::span<const camctl::ColorCorrespondence> correspondences);
  void setCorrespondences(const std::vector<camctl::ColorCorrespondence>& correspondences) {
    setCorrespondences(std::span<const camctl::ColorCorrespondence>(correspondences));
  }
  // Uses an already solved field as it is. Its (clustered) references become the
  // correspondences and its kernel the kernel; the cluster radius becomes 0, so that
  // re-solving (setKernel, a serialized copy) reproduces the same field.
  void setField(const camctl::ColorField& field);
  const std::vector<camctl::ColorCorrespondence>& getCorrespondences() const {
    return _correspondences;
  }
  const camctl::ColorField& getField() const { return _field; }

  // The basis function φ and its ε (ch. 5 eqs. 9–11); re-solves the field.
  void setKernel(const camctl::RbfKernel& kernel);
  const camctl::RbfKernel& getKernel() const { return _kernel; }
  // Clustering radius in DE76 (ch. 5 §2.1 "Discussion", default 1); re-solves the field.
  // Throws camctl::Error for a negative or non-finite radius.
  void setClusterRadius(double radius);
  double getClusterRadius() const { return _clusterRadius; }

  // --- evaluation --------------------------------------------------------------------
  // Blend factor b in [0, 1] along the field (ch. 5 §4.2): 0 is the identity, 1 the full
  // transfer. A uniform: changing it costs nothing. Throws camctl::Error outside [0, 1].
  void setBlend(float blend);
  float getBlend() const { return _blend; }
  // Field: Algorithm 2 per pixel. Lut3d: the field baked into a lutSize³ LUT (baked on
  // the CPU when the field or the size changes). Throws camctl::Error for a LUT size
  // outside [2, 256].
  void setMode(Mode mode, int lutSize);
  void setMode(Mode mode) { setMode(mode, _lutSize); }
  Mode getMode() const { return _mode; }
  void setLutSize(int lutSize) { setMode(_mode, lutSize); }
  int getLutSize() const { return _lutSize; }

  // --- GPU data (for tests and tools) --------------------------------------------------
  // RGBA32F, kReferencesPerRow wide, two rows per 256 references: row 2k holds the
  // centres (L, a, b, 0) of references 256k…, row 2k + 1 their weights (wL, wa, wb, 0).
  const osg::Image* getReferenceImage() const { return _referenceImage.get(); }
  // Reference capacity of the data texture (a multiple of kReferencesPerRow).
  int getReferenceCapacity() const { return _referenceCapacity; }
  // The baked LUT of Lut3d mode (blend 1); nullptr in Field mode or before the first cull.
  const osg::Image* getLutImage() const { return _lutImage.get(); }
  // The LUT that Lut3d mode uploads for `field` (at blend 1; node-sampled, on all hardware
  // threads): what bench_color measures against the direct field.
  static camctl::ColorLut3d bakeLut(const camctl::ColorField& field, int lutSize);
  // The render-to-texture camera of the children and its color texture.
  osg::Camera* getSceneCamera() const { return _sceneCamera.get(); }
  osg::Texture2D* getSceneTexture() const { return _sceneTexture.get(); }

  void traverse(osg::NodeVisitor& nv) override;

 protected:
  ~ColorBalancePass() override;

 private:
  void initialize();
  void solve(std::span<const camctl::ColorCorrespondence> correspondences,
             const camctl::RbfKernel& kernel, double clusterRadius);
  void uploadField();
  void rebakeLut();
  void buildSceneTarget(int width, int height);
  void updateKernelUniforms();

  // User-facing parameters (serialized).
  std::vector<camctl::ColorCorrespondence> _correspondences;
  camctl::RbfKernel _kernel;
  double _clusterRadius = 1.0;
  float _blend = 1.0f;
  Mode _mode = Field;
  int _lutSize = kDefaultLutSize;

  // Derived state.
  camctl::ColorField _field;
  bool _lutDirty = true;
  int _referenceCapacity = 0;
  osg::ref_ptr<osg::Image> _referenceImage;
  osg::ref_ptr<osg::Texture2D> _referenceTexture;
  osg::ref_ptr<osg::Image> _lutImage;
  osg::ref_ptr<osg::Texture3D> _lutTexture;

  int _sceneWidth = 0, _sceneHeight = 0;
  osg::ref_ptr<osg::Camera> _sceneCamera;
  osg::ref_ptr<osg::Texture2D> _sceneTexture;
  osg::ref_ptr<osg::Camera> _quadCamera;
  osg::ref_ptr<osg::Geode> _quad;
  osg::ref_ptr<osg::Program> _fieldProgram;
  osg::ref_ptr<osg::Program> _lutProgram;

  // The uniforms the pass updates (on the quad's state set).
  osg::ref_ptr<osg::Uniform> _blendUniform, _countUniform, _rowsUniform, _shapeUniform,
      _epsilonUniform, _alphaUniform, _lutSizeUniform;
};

}  // namespace osgCamCtl
