/**
 * The course Main's scene, built with nothing but the course's API, so that the same class builds
 * it on the project's framework and on a student's copy of the course's framework.
 */
package raytracer.course;
