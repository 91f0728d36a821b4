/**
 * {@code check}: grades an implementation of the course API (an impl folder, a jar, a class
 * folder, or every submission of a folder) against what the course asks, in child JVMs, and reports
 * a table, JSON ({@code docs/check-json.md}) or CSV. The checks themselves are in
 * {@link raytracer.check.course}; this package finds, compiles and runs implementations and
 * compares their pictures and times with the project's.
 */
package raytracer.check;
