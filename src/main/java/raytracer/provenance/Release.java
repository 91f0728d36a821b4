package raytracer.provenance;

/** Which build of the project this is, from its jar's manifest. */
public final class Release {

    private Release() {
    }

    /**
     * The package the jar's manifest opens to the project ({@code Add-Opens}, as pom.xml writes it), for
     * the command line's JIT policy; a JVM started on a class path gets it with {@code --add-opens
     * OPENS=ALL-UNNAMED}.
     */
    public static final String OPENS = "jdk.management/com.sun.management.internal";

    /** "raytracer 1.0.0"; "raytracer (development build)" for classes outside a jar. */
    public static String version() {
        final String v = Release.class.getPackage().getImplementationVersion();
        return "raytracer " + (v == null ? "(development build)" : v);
    }
}
