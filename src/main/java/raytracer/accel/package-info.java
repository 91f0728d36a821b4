/**
 * Bounding volume hierarchies in flat arrays, for the engine: built with the binned surface area
 * heuristic, or from Morton codes where there are so many items that the heuristic's build would
 * take longer than the render. Nothing here knows the course's classes; items are boxes given as
 * floats.
 */
package raytracer.accel;
