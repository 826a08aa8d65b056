/* accuracy_extremes.h: depth precision at the extremes (issue 7, docs/ACCURACY.md).
 *
 * A z-fighting probe: the screen is cut into PROBE_STRIPS vertical strips; strip i holds a pair
 * of parallel plates facing the camera at eye depth d_i (geometric from near to far), the front
 * plate nearer by the relative gap PROBE_GAP * d_i. The front plate is the true visible surface
 * in the strip. The whole probe and its camera may be translated (far from the origin) and
 * scaled. A render in which the back plate shows through the front one has z-fighting; the
 * measure is the share of covered pixels whose visible triangle differs from the double
 * reference's.
 */
#ifndef DELTA_ACCURACY_EXTREMES_H
#define DELTA_ACCURACY_EXTREMES_H

#include "accuracy_render.h"

#define PROBE_STRIPS 16
#define PROBE_GAP 1e-4

struct ExtremeCase {
  double near_far_ratio; /* far / near of the camera; the plates span it */
  double translate;      /* the probe and camera moved by (t, t, t) */
  double scale;          /* every length multiplied by this */
};

/* The extremes measured (delta_accuracy --extremes) and tested (tests/accuracy): far/near from
 * 1.1 to 1e7; translated by 1e4 and 1e6; scaled by 1e-6 and 1e6. */
#define NUM_EXTREME_CASES 13
extern const ExtremeCase extreme_cases[NUM_EXTREME_CASES];
extern const char* const extreme_case_names[NUM_EXTREME_CASES];

/* The remedy's bound: at most this share of a visible surface's interior pixels shows another
 * surface than the double reference (docs/ACCURACY.md). */
#define REMEDY_MAX_VISIBLE_ERROR 1e-4

/* The probe's triangles (4 per strip) into scene (replaced) and its view into setup (res x res,
 * one light at the eye). 0, or -1 with a message. */
int probe_build(const ExtremeCase* c, int res, Scene* scene, FrameSetup* setup, char* err, size_t errlen);

/* Share (0..1) of the reference's covered pixels whose visible triangle differs in test. */
double visible_surface_error(const AccBuffer* reference, const AccBuffer* test);

/* The remedy: reversed float depth (near / d), vertices relative to the eye. */
void accuracy_config_remedy(AccuracyConfig* config);

#endif
