/**
 * Pictures in and out: PNG and PFM files, written atomically (a failed run leaves the old file),
 * and differences between two pictures (RMSE, differing pixels, a heat map).
 */
package raytracer.image;
