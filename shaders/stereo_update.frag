#version 120
// GPU-resident temporal stereo controller: thesis ch. 4 Algorithm 1 with eq. 30-31 and
// the constraints eq. 22/29, run in a shader (§5). It reads the min-max scene depth
// (1x1 texture of the reduction) and the previous state, and writes the new state; the
// eyes read texel 0 without a CPU round trip. Mirrors camctl::StereoController::update.
// State texels (RGBA32F, 3x1):
//   0: (b, c_cvg, sensor shift h / w_i, initialized)
//   1: (perceived near, perceived far, engaged, last step)
//   2: (tuned b, tuned c_cvg, has tuned, 0)        -- fail-safe calibration
// Last step codes follow camctl::StereoController::Step (0 None .. 4 KeptPrevious).
uniform sampler2D camctl_minMax;     // (c1, c2), 0 = nothing rendered
uniform sampler2D camctl_previous;   // the state above, previous frame
uniform vec3 camctl_display;         // (d_e, d_v, w_s)
uniform float camctl_imageWidth;     // w_i (ch. 4 eq. 3)
uniform float camctl_focalLength;    // f
uniform vec2 camctl_targetRange;     // [z1, z2]
uniform float camctl_velocity;       // v (eq. 30); >= 1e29 means infinity
uniform float camctl_timeStep;       // Δt, seconds
uniform float camctl_failSafe;       // 1: fail-safe mode (§6.1)
uniform float camctl_failSafeTolerance;

const float kInfinity = 1e30;
const float kNone = 0.0;
const float kSnapped = 1.0;
const float kInterpolated = 2.0;
const float kHeld = 3.0;
const float kKeptPrevious = 4.0;

bool isInfinite(float x) { return abs(x) >= 1e29; }

float divergenceDisparity() { return camctl_display.x * camctl_imageWidth / camctl_display.z; }

// eq. 14, then eq. 4 solved for d.
float disparityForDepth(float z) {
  float parallax = camctl_display.x * z / (camctl_display.y + z);
  return parallax * camctl_imageWidth / camctl_display.z;
}

// eq. 5; infinity at or beyond the divergence disparity.
float depthForDisparity(float d) {
  float dInf = divergenceDisparity();
  if (d >= dInf) return kInfinity;
  return camctl_display.y * d / (dInf - d);
}

// eq. 11 at both ends of the scene range.
vec2 perceivedRange(vec2 stereo, vec2 scene) {
  float fb = camctl_focalLength * stereo.x;
  return vec2(depthForDisparity(fb * (1.0 / stereo.y - 1.0 / scene.x)),
              depthForDisparity(fb * (1.0 / stereo.y - 1.0 / scene.y)));
}

bool contains(vec2 outer, vec2 inner, float tolerance) {
  return inner.x >= outer.x - tolerance && inner.x <= outer.y + tolerance &&
         inner.y >= outer.x - tolerance && inner.y <= outer.y + tolerance;
}

// eq. 22 and eq. 29; .z = 1 when the result is a valid (positive, finite) rig.
vec3 solve(vec2 scene, vec2 target) {
  float c1 = scene.x, c2 = scene.y;
  float d1 = disparityForDepth(target.x), d2 = disparityForDepth(target.y);
  float convergence = c1 * c2 * (d1 - d2) / (c1 * d1 - c2 * d2);
  float interaxial = c1 * c2 * (d1 - d2) / (camctl_focalLength * (c1 - c2));
  bool valid = interaxial > 0.0 && convergence > 0.0 && !isInfinite(interaxial) &&
               !isInfinite(convergence);
  return vec3(interaxial, convergence, valid ? 1.0 : 0.0);
}

// eq. 30
float interpolationFactor(vec2 from, vec2 to) {
  if (isInfinite(from.x) || isInfinite(from.y)) return 1.0;
  float meanLength = 0.5 * (abs(from.x - to.x) + abs(from.y - to.y));
  if (!(meanLength > 0.0)) return 1.0;
  if (camctl_velocity >= 1e29) return 1.0;
  return min(camctl_velocity * camctl_timeStep / meanLength, 1.0);
}

vec4 texel(sampler2D state, float index) { return texture2D(state, vec2((index + 0.5) / 3.0, 0.5)); }

void main() {
  vec4 current = texel(camctl_previous, 0.0);
  vec4 status = texel(camctl_previous, 1.0);
  vec4 tuned = texel(camctl_previous, 2.0);
  vec2 stereo = current.xy;
  bool initialized = current.w > 0.5;
  vec2 perceived = status.xy;
  bool engaged = status.z > 0.5;
  float step = kNone;
  bool hasTuned = tuned.z > 0.5;
  bool failSafe = camctl_failSafe > 0.5;
  vec2 target = camctl_targetRange;
  vec2 scene = texture2D(camctl_minMax, vec2(0.5, 0.5)).rg;

  if (!(scene.x > 0.0 && scene.y > scene.x)) {
    step = kKeptPrevious;  // nothing rendered: keep the previous parameters
  } else if (!initialized) {
    vec3 solution = solve(scene, target);
    if (solution.z > 0.5) {
      stereo = solution.xy;
      perceived = target;
      initialized = true;
      engaged = true;
      step = kSnapped;
      if (failSafe) {
        tuned = vec4(stereo, 1.0, 0.0);
        hasTuned = true;
        engaged = false;
      }
    } else {
      step = kKeptPrevious;
    }
  } else {
    vec2 now = perceivedRange(stereo, scene);  // Algorithm 1, line 3
    bool fits = contains(target, now, camctl_failSafeTolerance);
    if (failSafe && !engaged && fits) {
      perceived = now;
      step = kHeld;
    } else {
      bool homing = false;
      vec2 desired = target;
      if (failSafe && hasTuned) {
        vec2 tunedRange = perceivedRange(tuned.xy, scene);
        homing = contains(target, tunedRange, camctl_failSafeTolerance);
        if (homing) desired = tunedRange;
      }
      float factor = interpolationFactor(now, desired);                        // line 4
      vec2 next = factor >= 1.0 ? desired : (1.0 - factor) * now + factor * desired;  // line 5
      vec3 solution = solve(scene, next);                                     // line 6
      bool reached = factor >= 1.0;
      if (solution.z > 0.5) {
        stereo = solution.xy;
        perceived = next;
        engaged = true;
        step = kInterpolated;
      } else {
        solution = solve(scene, desired);
        reached = solution.z > 0.5;
        if (reached) {
          stereo = solution.xy;
          perceived = desired;
          initialized = true;
          engaged = true;
          step = kSnapped;
        } else {
          step = kKeptPrevious;
        }
      }
      if (homing && reached) {
        stereo = tuned.xy;
        engaged = false;
      }
    }
  }

  float imageShift = camctl_focalLength * stereo.x / (2.0 * stereo.y);  // eq. 9
  float sensorShift = initialized ? imageShift / camctl_imageWidth : 0.0;
  float index = floor(gl_FragCoord.x);
  if (index < 0.5)
    gl_FragColor = vec4(stereo, sensorShift, initialized ? 1.0 : 0.0);
  else if (index < 1.5)
    gl_FragColor = vec4(perceived, engaged ? 1.0 : 0.0, step);
  else
    gl_FragColor = vec4(tuned.xy, hasTuned ? 1.0 : 0.0, 0.0);
}
