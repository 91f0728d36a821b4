/**
 * Whose code a class is: {@link raytracer.provenance.Own} marks the project's classes, so that code
 * a user put before the project on the class path keeps its own behaviour;
 * {@link raytracer.provenance.Blame} finds the user's line in a stack trace;
 * {@link raytracer.provenance.Release} names the build.
 */
package raytracer.provenance;
