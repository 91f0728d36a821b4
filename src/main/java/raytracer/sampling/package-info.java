/**
 * Where a pixel's samples go: the course's grid ({@link raytracer.sampling.SampleGrid}, accumulated
 * in float as the course does), stratified jitter and Owen-scrambled Sobol points
 * ({@link raytracer.sampling.SamplePattern}), walked pixel by pixel by
 * {@link raytracer.sampling.SamplePositions}. Jitter and Sobol positions are pure functions of the
 * seed, the pixel and the sample's number, so a pixel gets the same positions whichever thread
 * renders it and in whatever order.
 */
package raytracer.sampling;
