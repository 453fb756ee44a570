#version 120
// Color balancing by a baked 3D LUT (camctl::ColorLut3d of the field at blend 1, over the
// unit sRGB cube), interpolated tetrahedrally exactly as camctl::ColorLut3d::lookup and
// ffmpeg's lut3d (interp=tetrahedral, its default) do: the cell is split along its
// 000–111 diagonal into 6 tetrahedra, the one holding the color is picked by the order of
// its fractions, and its 4 corners are blended barycentrically. The 3D texture is
// filtered NEAREST and read at node centres: node k of N along an axis lies at texture
// coordinate (k + 0.5) / N. A blend b < 1 moves the color along the field in Lab
// (ch. 5 §4.2): e + b (LUT(e) - e), the field's vector recovered from the LUT.
uniform sampler2D camctl_scene;
uniform sampler3D camctl_lut;  // RGB32F, N³, nearest filtering, clamped
uniform float camctl_lutSize;  // N
uniform float camctl_blend;
varying vec2 camctl_texCoord;

vec3 camctl_srgbToLab(vec3 srgb);  // color/color_space.glsl
vec3 camctl_labToSrgb(vec3 lab);

vec3 node(vec3 cell, vec3 offset) {
  return texture3D(camctl_lut, (cell + offset + 0.5) / camctl_lutSize).rgb;
}

vec3 tetrahedral(vec3 rgb) {
  vec3 u = clamp(rgb, 0.0, 1.0) * (camctl_lutSize - 1.0);
  vec3 cell = min(floor(u), vec3(camctl_lutSize - 2.0));
  vec3 f = u - cell;
  // Without branches (divergent branches run all six cases on a SIMD rasterizer such as
  // llvmpipe): the inner corners are the axis of the largest fraction and all axes but
  // that of the smallest; where fractions tie, the corner in question gets weight 0. The
  // same choice as the CPU's (>= for the largest, <= for the smallest).
  float high = max(f.r, max(f.g, f.b));
  float low = min(f.r, min(f.g, f.b));
  float middle = f.r + f.g + f.b - high - low;
  float rHigh = step(f.g, f.r) * step(f.b, f.r);
  float gHigh = (1.0 - rHigh) * step(f.b, f.g);
  float rLow = step(f.r, f.g) * step(f.r, f.b);
  float gLow = (1.0 - rLow) * step(f.g, f.b);
  vec3 first = vec3(rHigh, gHigh, 1.0 - rHigh - gHigh);
  vec3 second = vec3(1.0) - vec3(rLow, gLow, 1.0 - rLow - gLow);
  return (1.0 - high) * node(cell, vec3(0.0)) + (high - middle) * node(cell, first) +
         (middle - low) * node(cell, second) + low * node(cell, vec3(1.0));
}

void main() {
  vec4 pixel = texture2D(camctl_scene, camctl_texCoord);
  if (camctl_blend <= 0.0) {
    gl_FragColor = pixel;
    return;
  }
  vec3 mapped = tetrahedral(pixel.rgb);
  if (camctl_blend < 1.0) {
    vec3 lab = camctl_srgbToLab(pixel.rgb);
    mapped = camctl_labToSrgb(lab + camctl_blend * (camctl_srgbToLab(mapped) - lab));
  }
  gl_FragColor = vec4(clamp(mapped, 0.0, 1.0), pixel.a);
}
