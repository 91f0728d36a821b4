/**
 * The render engine: a scene's course object graph compiled once into flat arrays (triangles and
 * spheres packed in BVH leaf order, planes and other unbounded objects kept aside), searched without
 * allocating, with the course's hit objects built only for the nearest hit and a first-blocker
 * query for shadow rays. Objects of classes it does not know stay opaque and answer through their
 * own {@code hit}.
 */
package raytracer.engine;
