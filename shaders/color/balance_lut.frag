#version 120
// Color balancing by a baked 3D LUT (camctl::ColorLut3d of the field at blend 1, over the
// unit sRGB cube): one hardware-trilinear lookup per pixel. Node k of N along an axis
// lies at texture coordinate (k + 0.5) / N. A blend b < 1 moves the color along the
// field in Lab: e + b (LUT(e) - e), the field's vector recovered from the LUT.
uniform sampler2D camctl_scene;
uniform sampler3D camctl_lut;  // RGB32F, N³, linear filtering, clamped
uniform float camctl_lutSize;  // N
uniform float camctl_blend;
varying vec2 camctl_texCoord;

vec3 camctl_srgbToLab(vec3 srgb);  // color/color_space.glsl
vec3 camctl_labToSrgb(vec3 lab);

void main() {
  vec4 pixel = texture2D(camctl_scene, camctl_texCoord);
  if (camctl_blend <= 0.0) {
    gl_FragColor = pixel;
    return;
  }
  vec3 coordinate = (clamp(pixel.rgb, 0.0, 1.0) * (camctl_lutSize - 1.0) + 0.5) / camctl_lutSize;
  vec3 mapped = texture3D(camctl_lut, coordinate).rgb;
  if (camctl_blend < 1.0) {
    vec3 lab = camctl_srgbToLab(pixel.rgb);
    mapped = camctl_labToSrgb(lab + camctl_blend * (camctl_srgbToLab(mapped) - lab));
  }
  gl_FragColor = vec4(clamp(mapped, 0.0, 1.0), pixel.a);
}
