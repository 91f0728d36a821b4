/**
 * The course Main's scene written with the course's API alone, so that the one class builds it on
 * the project's framework and on a student's copy of the course's framework (where {@code check}
 * builds it); the project's own scenes are in {@code raytracer.scene}.
 */
package raytracer.course;
