#version 120
// Thesis ch. 4 §5, Fig. 12, later min-max passes: each output texel reduces a 2x2 patch
// of (min, max) texels; texels outside an odd-sized input and empty texels (0) are skipped.
uniform sampler2D camctl_input;  // RG: (min, max) linear eye depth, 0 = nothing rendered
uniform vec2 camctl_inputSize;

void main() {
  vec2 base = floor(gl_FragCoord.xy) * 2.0;
  float lo = 0.0;
  float hi = 0.0;
  for (int j = 0; j < 2; ++j) {
    for (int i = 0; i < 2; ++i) {
      vec2 texel = base + vec2(float(i), float(j));
      if (texel.x >= camctl_inputSize.x || texel.y >= camctl_inputSize.y) continue;
      vec2 range = texture2D(camctl_input, (texel + 0.5) / camctl_inputSize).rg;
      if (range.x > 0.0) lo = lo > 0.0 ? min(lo, range.x) : range.x;
      hi = max(hi, range.y);
    }
  }
  gl_FragColor = vec4(lo, hi, 0.0, 1.0);
}
