#version 120
// sRGB <-> linear RGB <-> CIE XYZ <-> CIE L*a*b* (D65) on the GPU: the same formulas and
// constants as camctl/color/ColorSpace.h (IEC 61966-2-1 transfer function applied to the
// magnitude, so out-of-gamut values pass through; exact CIE constants). The RGB <-> XYZ
// matrices and the white point are uniforms set from the CPU's, so both sides use the
// very same numbers. Linked into the color balancing programs (ColorBalancePass).
uniform vec3 camctl_rgbToXyz[3];  // rows of camctl::linearRgbToXyzMatrix()
uniform vec3 camctl_xyzToRgb[3];  // rows of camctl::xyzToLinearRgbMatrix()
uniform vec3 camctl_white;        // camctl::d65White()

const float kLabEpsilon = 216.0 / 24389.0;  // (6/29)^3
const float kLabKappa = 24389.0 / 27.0;     // (29/3)^3

float camctl_srgbToLinear(float encoded) {
  float m = abs(encoded);
  float linear = m <= 0.04045 ? m / 12.92 : pow((m + 0.055) / 1.055, 2.4);
  return encoded < 0.0 ? -linear : linear;
}

float camctl_linearToSrgb(float linear) {
  float m = abs(linear);
  float encoded = m <= 0.0031308 ? 12.92 * m : 1.055 * pow(m, 1.0 / 2.4) - 0.055;
  return linear < 0.0 ? -encoded : encoded;
}

float camctl_labF(float t) {
  return t > kLabEpsilon ? pow(t, 1.0 / 3.0) : (kLabKappa * t + 16.0) / 116.0;
}

float camctl_labFInverse(float f) {
  float cube = f * f * f;
  return cube > kLabEpsilon ? cube : (116.0 * f - 16.0) / kLabKappa;
}

vec3 camctl_srgbToLab(vec3 srgb) {
  vec3 linear = vec3(camctl_srgbToLinear(srgb.r), camctl_srgbToLinear(srgb.g),
                     camctl_srgbToLinear(srgb.b));
  vec3 xyz = vec3(dot(camctl_rgbToXyz[0], linear), dot(camctl_rgbToXyz[1], linear),
                  dot(camctl_rgbToXyz[2], linear)) / camctl_white;
  float fx = camctl_labF(xyz.x), fy = camctl_labF(xyz.y), fz = camctl_labF(xyz.z);
  return vec3(116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz));
}

vec3 camctl_labToSrgb(vec3 lab) {
  float fy = (lab.x + 16.0) / 116.0;
  float fx = fy + lab.y / 500.0;
  float fz = fy - lab.z / 200.0;
  // L* itself decides the branch for Y, as on the CPU.
  float y = lab.x > kLabKappa * kLabEpsilon ? fy * fy * fy : lab.x / kLabKappa;
  vec3 xyz = camctl_white * vec3(camctl_labFInverse(fx), y, camctl_labFInverse(fz));
  vec3 linear = vec3(dot(camctl_xyzToRgb[0], xyz), dot(camctl_xyzToRgb[1], xyz),
                     dot(camctl_xyzToRgb[2], xyz));
  return vec3(camctl_linearToSrgb(linear.r), camctl_linearToSrgb(linear.g),
              camctl_linearToSrgb(linear.b));
}
