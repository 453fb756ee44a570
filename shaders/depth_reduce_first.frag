#version 120
// Thesis ch. 4 §5, Fig. 12, first min-max pass: each output texel holds the (min, max)
// linear eye depth c of a 2x2 patch of the depth buffer. Texels outside an odd-sized
// input and background (window depth 1) are skipped; 0 means "nothing rendered".
uniform sampler2D camctl_input;   // window depth in [0, 1]
uniform vec2 camctl_inputSize;    // texels
// Projection terms for linear depth (OSG row-vector matrices): A = P(2,2), B = P(3,2).
// Perspective: c = B / (z_ndc + A); orthographic: c = (B - z_ndc) / A.
uniform vec2 camctl_depthToEye;
uniform float camctl_orthographic;

float eyeDepth(float windowDepth) {
  float ndc = 2.0 * windowDepth - 1.0;
  if (camctl_orthographic > 0.5) return (camctl_depthToEye.y - ndc) / camctl_depthToEye.x;
  return camctl_depthToEye.y / (ndc + camctl_depthToEye.x);
}

void main() {
  vec2 base = floor(gl_FragCoord.xy) * 2.0;
  float lo = 0.0;
  float hi = 0.0;
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      vec2 texel = base + vec2(float(i), float(j));
      if (texel.x >= camctl_inputSize.x || texel.y >= camctl_inputSize.y) continue;
      float d = texture2D(camctl_input, (texel + 0.5) / camctl_inputSize).r;
      if (d >= 1.0) continue;
      float c = eyeDepth(d);
      if (!(c > 0.0)) continue;
      lo = lo > 0.0 ? min(lo, c) : c;
      hi = max(hi, c);
    }
  }
  gl_FragColor = vec4(lo, hi, 0.0, 1.0);
}
