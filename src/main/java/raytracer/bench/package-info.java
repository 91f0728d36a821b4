/**
 * The benchmark ({@code bench}, {@link raytracer.bench.Bench}): every accelerator, engine and
 * sampler on the benchmark scenes, warm, with the error against a ground truth, the box and
 * triangle tests per ray (counted in a JVM of their own), whole-process times and the kernels'
 * accuracy; written as results.md, results.csv and a time-against-error plot.
 */
package raytracer.bench;
