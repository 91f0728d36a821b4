/**
 * Acceleration structures for the engine, on numbers only: bounding volume hierarchies in flat
 * arrays ({@link raytracer.accel.FlatBvh}), built with the binned surface area heuristic or from
 * Morton codes where there are so many items that the heuristic's build would take longer than the
 * render, and bins of items by their direction from one point ({@link raytracer.accel.RadialBins}),
 * for the rays from a camera and towards a light. Nothing here knows the course's classes or the
 * engine's shapes: items are numbers with boxes given as floats.
 */
package raytracer.accel;
