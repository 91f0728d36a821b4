package raytracer;

/**
 * The JUnit 4 category of the project's own tests in the course's style: the course profile
 * ({@code mvn -Pcourse test}) leaves out this category and the JUnit 5 tag {@code project}, so that it
 * runs a student's tests and none of the project's.
 */
public interface ProjectTests {
}
