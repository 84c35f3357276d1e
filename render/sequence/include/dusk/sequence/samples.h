// The samples of a frame for exact motion blur and depth of field, accumulated in a float target
// (the way an offline renderer does both; report chapter 6 does them as post effects, which
// dusk offers beside these, in dusk/post/).
//
// Sample k of N is a point in time, on the lens and in the pixel:
//  - time: a fraction of the frame inside the shutter interval. The shutter is open for
//    `shutter` frames (Blender's "shutter", 0.5 = a 180° shutter angle), starting at the frame
//    (position start), centred on it (center) or ending at it (end). The N times are the
//    stratified lattice (k / N + 1/2) mod 1 over the interval: one in each of N equal strata, and
//    sample 0 exactly at the interval's middle.
//  - lens: a point of the unit aperture (a disc; a regular polygon of `blades` sides, turned by
//    `rotation`) from Roberts' R2 sequence started at (1/2, 1/2), so that sample 0 is the centre
//    (Shirley & Chiu's concentric mapping for the disc).
//  - pixel: a sub-pixel offset in [-1/2, 1/2)² from Halton (2, 3) shifted by a half, 0 for sample 0.
// So one sample is the plain pinhole render at the frame's time, and sample 0 of any N is the
// render the depth and motion-vector AOVs come from.
//
// Thin lens: focal length from the horizontal field of view and the sensor width (f = w / 2 /
// tan(hfov / 2), as Blender's sensor fit "horizontal"), aperture radius f / (2 N) for f-stop N.
// Each lens sample moves the eye across the aperture and shears the frustum so the plane at the
// focus distance stays put (accumulation-buffer depth of field, Haeberli & Akeley 1990).
// The report: Hoedt and Christoffersen, "Rendering natural looking outdoor environments", Aarhus University, 2010.
#pragma once

#include <vector>

#include <glm/glm.hpp>

namespace dusk::sequence {

struct ShutterSettings {
  enum class Position { kStart, kCenter, kEnd };
  double shutter = 0;  // frames the shutter is open (0: no motion blur)
  Position position = Position::kCenter;
};

struct LensSettings {
  double f_stop = 0;           // 0: a pinhole (no depth of field)
  double focus_distance = 10;  // metres, along the view axis
  double sensor_width = 36;    // millimetres
  int blades = 0;              // 0: a round aperture; 3 or more: a polygon
  double rotation_deg = 0;     // of the polygon
};

struct FrameSample {
  double time = 0;          // frames, relative to the frame (e.g. -0.25 .. 0.25 for a centred 0.5 shutter)
  glm::dvec2 lens{0.0};     // on the unit aperture
  glm::dvec2 pixel{0.0};    // sub-pixel offset
};

std::vector<FrameSample> frameSamples(int samples, const ShutterSettings& shutter, const LensSettings& lens);

// [0, 1) Halton radical inverse of i in base b.
double radicalInverse(int i, int base);
// Shirley & Chiu's concentric map of [0, 1)² onto the unit disc.
glm::dvec2 concentricDisc(double u, double v);
// [0, 1)² onto a regular polygon of `blades` sides inscribed in the unit circle (uniform by area).
glm::dvec2 polygonAperture(double u, double v, int blades, double rotation_deg);

// Focal length (mm) of a camera with vertical field of view `vfov_deg` and aspect width / height.
double focalLengthMm(double vfov_deg, double aspect, double sensor_width_mm);
// Aperture radius in metres for a focal length (mm) and f-stop (0 for f_stop 0).
double apertureRadius(double focal_mm, double f_stop);

// The projection moved by (dx, dy) in NDC units: every point's NDC shifts by that much.
glm::dmat4 shiftedProjection(glm::dmat4 projection, double dx, double dy);
// The view and projection of a lens sample: the eye moved by `offset` metres in its own x/y
// plane, the frustum sheared so the plane at `focus` metres projects as in the pinhole view.
void lensView(const glm::dmat4& view, const glm::dmat4& projection, const glm::dvec2& offset, double focus, glm::dmat4& out_view,
              glm::dmat4& out_projection);

}  // namespace dusk::sequence
