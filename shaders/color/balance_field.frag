#version 120
// Color balancing by the normalized-RBF transfer field, per pixel (thesis ch. 5 §3,
// Algorithm 2; the field of ch. 5 eq. 8, the blend of §4.2). The references' centres c_i
// and weights w_i come from a float data texture, 256 references per pair of rows: row
// 2k holds c_i, row 2k + 1 holds w_i of references 256k … 256k + 255.
uniform sampler2D camctl_scene;       // the children, rendered at the viewport's size
uniform sampler2D camctl_references;  // RGBA32F, 256 wide, nearest filtering
uniform int camctl_referenceCount;
uniform float camctl_referenceRows;   // height of the data texture in texels
uniform int camctl_kernelShape;       // 0 adapted Shepard, 1 Gaussian, 2 inverse quadric
uniform float camctl_epsilon;
uniform float camctl_alpha;           // the inverse quadric's floor
uniform float camctl_blend;
varying vec2 camctl_texCoord;

vec3 camctl_srgbToLab(vec3 srgb);  // color/color_space.glsl
vec3 camctl_labToSrgb(vec3 lab);

const float kReferencesPerRow = 256.0;

// Line 6 of Algorithm 2: [c_i, w_i] <- dataTexture(i).
void reference(int i, out vec3 center, out vec3 weight) {
  float index = float(i);
  float block = floor(index / kReferencesPerRow);
  float u = (index - block * kReferencesPerRow + 0.5) / kReferencesPerRow;
  center = texture2D(camctl_references, vec2(u, (2.0 * block + 0.5) / camctl_referenceRows)).rgb;
  weight = texture2D(camctl_references, vec2(u, (2.0 * block + 1.5) / camctl_referenceRows)).rgb;
}

void main() {
  vec4 pixel = texture2D(camctl_scene, camctl_texCoord);  // line 1
  if (camctl_referenceCount == 0 || camctl_blend <= 0.0) {
    gl_FragColor = pixel;  // the identity, exactly
    return;
  }
  vec3 lab = camctl_srgbToLab(pixel.rgb);  // line 2
  // The Gaussian underflows far from every reference (float: beyond ε r ≈ 9.3); eq. 8 is
  // a ratio, so its φ_i are scaled by 1 / φ_nearest = exp(ε² r_nearest²) first. That is
  // the same field, and where all φ_i underflow it gives the limit the CPU uses (the
  // nearest reference's weight).
  float shift = 0.0;
  if (camctl_kernelShape == 1) {
    shift = 1e30;
    for (int i = 0; i < camctl_referenceCount; ++i) {
      vec3 center, weight;
      reference(i, center, weight);
      vec3 d = center - lab;
      shift = min(shift, dot(d, d));
    }
  }
  vec3 v = vec3(0.0);  // line 3
  float s = 0.0;       // line 4
  float epsilon2 = camctl_epsilon * camctl_epsilon;
  for (int i = 0; i < camctl_referenceCount; ++i) {  // line 5
    vec3 center, weight;
    reference(i, center, weight);
    vec3 d = center - lab;
    float d2 = dot(d, d);
    float r;  // line 7: φ(c_i, e)
    if (camctl_kernelShape == 0) {
      r = exp(-camctl_epsilon * log(1.0 + sqrt(d2)));  // ch. 5 eq. 9: (1 + r)^-ε
    } else if (camctl_kernelShape == 1) {
      r = exp(-epsilon2 * (d2 - shift));  // ch. 5 eq. 10, decaying form exp(-(ε r)²)
    } else {
      r = (1.0 - camctl_alpha) / (1.0 + epsilon2 * d2) + camctl_alpha;  // ch. 5 eq. 11
    }
    v += r * weight;  // line 8
    s += r;           // line 9
  }
  if (s > 0.0) lab += camctl_blend * v / s;  // line 11, blended along the field
  gl_FragColor = vec4(clamp(camctl_labToSrgb(lab), 0.0, 1.0), pixel.a);  // line 12
}
