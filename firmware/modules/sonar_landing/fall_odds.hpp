#pragma once

namespace sonar_landing {

// How far a low top's falling edge may have come before the top's end, as an extra standard
// deviation of that edge. Its readings scatter (the sonar's noise, and what the height estimate
// wandered since the ground reference was taken: 2 cm over a chord in 5 m/s wind) about a mean
// only a few centimetres above the "off" threshold, so a run of readings under it can come
// anywhere over the top. 20 m, 0.05-0.3 m in wind, seed 43: a 6 cm top's steps averaged 2.4 cm
// against a threshold of 1.9 cm, and its east edge fell 0.28 m early, fused with a sharp edge's
// sigma (0.038 m). z = (mean_m - threshold_m) / sd_m is the top's margin in its own spread.
// Measured over 783 falls of low tops (under 0.19 m) in 5 m/s wind, 3 m and 20 m regions,
// seeds 1-100: their error's rms is 0.30 m at z 1.5-2, 0.17 m at 2.5-3, 0.10 m at 3-3.5 and
// 0.07 m past 3.5; the extra sigma is 0.12 m a unit of z under 3, at most 0.45 m and what an
// error uniform over the chord flown over the top (chord_m) would be; the controller takes the
// larger of it and the edge's spread (both are the step's error). From z 4 (the fit) it
// cost the 3 m row in wind 14 s of its median (25.7 -> 39.3 s, past #17's 30 s) for no better
// maxima. The Gaussian tail's odds of a run of two under the threshold, uniform over the chord,
// were tried first: twice the error at z 1.5, half at 2.5-3 (the wander grows over the chord,
// so an early fall comes near its end, not anywhere).
float premature_fall_sigma(float mean_m, float sd_m, float threshold_m, float chord_m);

}  // namespace sonar_landing
