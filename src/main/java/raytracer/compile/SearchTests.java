package raytracer.compile;

import raytracer.engine.Query;

/**
 * How many rays the engine traced and how many box and triangle tests their searches made, for the
 * benchmark; the tests are counted only in a JVM that counts ({@link Query#COUNTING}).
 */
public record SearchTests(long cameraRays, long cameraBoxTests, long cameraTriangleTests, long shadowRays,
        long shadowBoxTests, long shadowTriangleTests) {

    public static final SearchTests NONE = new SearchTests(0, 0, 0, 0, 0, 0);

    public SearchTests plus(final SearchTests o) {
        return new SearchTests(cameraRays + o.cameraRays, cameraBoxTests + o.cameraBoxTests,
                cameraTriangleTests + o.cameraTriangleTests, shadowRays + o.shadowRays, shadowBoxTests + o.shadowBoxTests,
                shadowTriangleTests + o.shadowTriangleTests);
    }

    public double boxTestsPerCameraRay() {
        return (double) cameraBoxTests / cameraRays;
    }

    public double triangleTestsPerCameraRay() {
        return (double) cameraTriangleTests / cameraRays;
    }

    public double boxTestsPerShadowRay() {
        return (double) shadowBoxTests / shadowRays;
    }

    public double triangleTestsPerShadowRay() {
        return (double) shadowTriangleTests / shadowRays;
    }
}
