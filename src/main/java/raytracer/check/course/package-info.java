/**
 * The checks that {@code check} runs inside the implementation's JVM, written against the course's
 * API alone (LayeringTest keeps it so), by section: the API, behaviour, robustness, the course
 * scene. {@link raytracer.check.course.CheckProcess} is that JVM's main;
 * {@link raytracer.check.course.Protocol} is what it tells its parent.
 */
package raytracer.check.course;
