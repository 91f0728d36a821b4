package raytracer.provenance;

/** Which build of the project this is, from its jar's manifest. */
public final class Release {

    private Release() {
    }

    /** "raytracer 1.0.0"; "raytracer (development build)" for classes outside a jar. */
    public static String version() {
        final String v = Release.class.getPackage().getImplementationVersion();
        return "raytracer " + (v == null ? "(development build)" : v);
    }
}
