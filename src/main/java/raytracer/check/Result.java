package raytracer.check;

import raytracer.check.course.Status;

/** One line of the report. */
public record Result(String section, String name, Status status, String figure) {
}
