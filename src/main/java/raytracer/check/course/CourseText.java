package raytracer.check.course;

/**
 * The sentences of the course's project texts and Javadoc that the course checks rest on, quoted
 * (the English text of summer 2023 where the editions agree; the 2015 and 2020 German texts where
 * they differ). A check that can fail an implementation in the course verdict cites one of these.
 */
final class CourseText {

    private CourseText() {
    }

    private static final String T2023 = "Prog2 project text (SS 2023), ";

    static final String API = T2023 + "§1: \"Files to be edited are: geom/GeomFactory.java, shade/ShaderFactory.java, "
            + "core/OBJReader.java and core/def/BVH.java. All other existing files will be overwritten.\"";

    static final String PLANE = T2023 + "§3.2 Plane: \"If the denominator is 0, the ray is parallel to the plane and "
            + "thus the plane is not hit. [...] λ must not be negative, otherwise the intersection point is behind the "
            + "starting point of the ray.\"";

    static final String HIT_RANGE = "Primitive Javadoc, hit(Ray ray, Obj obj, float tmin, float tmax): \"Computes a hit "
            + "point with the given parameters [...] @param tmin The minimum distance @param tmax The maximum distance\"";

    static final String SHADOW = T2023 + "§4.2: \"If another object is hit on the way, the light source is covered by "
            + "it\"";

    static final String OBJ_READER_EACH = "OBJReader Javadoc: \"Reads an OBJ file and uses the given shader for all "
            + "triangles. While loading the triangles they are inserted into the given acceleration structure "
            + "accelerator.\"";

    static final String PLANE_UV = T2023 + "§3.2: \"Use the already implemented geom.Util.computePlaneUV() method to "
            + "complete getUV() [...] The parameters of computePlaneUV() are the normal and the receptor point of the "
            + "plane and the point of impact.\"";

    static final String SPHERE = T2023 + "§3.2 Spheres: \"the smaller solution for λ must not be negative, otherwise "
            + "the intersection point is again behind the starting point of the ray. The larger solution is always to be "
            + "ignored\"; §3.2 Bounding Box: \"the bounding box of a sphere has as side lengths exactly the diameter of "
            + "the sphere\"";

    static final String SPHERE_NORMAL_UV = T2023 + "§4.1 Phong: \"(scalar product of normal of the surface n and vector "
            + "to the light source v greater than 0). Both vectors must be normalized.\"; §3.2: \"The parameter of "
            + "computeSphereUV() is the vector from the center of the sphere to the point of impact.\"";

    static final String EQUALS = T2023 + "§1: \"Implement the hashCode() and equals(Object) methods for the Plane and "
            + "Sphere classes.\"";

    static final String SHADER_FACTORY = "ShaderFactory Javadoc: createCheckerBoard \"@throws IllegalArgumentException "
            + "If the scale value is not a valid number (must be positive [2015–2021; 2023–2024: non-negative], "
            + "representing a number, not infinity). In addition to that the two shaders must be instance values (not "
            + "null). @throws UnsupportedOperationException If the scale factor is equal to zero (with respect to "
            + "epsilon)\"; createPhong \"@throws IllegalArgumentException If the diffuse, specular or shininess parts are "
            + "not valid numbers (must be positive [2023–2024: non-negative], representing a number, not infinity). In "
            + "addition to that the shader and the ambient color must be instance values (not null).\"";

    static final String OBJ_READER = T2023 + "§5.1: \"We consider only vertices and sides [...] All other definitions "
            + "and comment lines (starting with a #) are to be ignored.\", §1: \"make sure to scale and move the read "
            + "object correctly\"; OBJReader Javadoc: \"@throws IllegalArgumentException If the filename is null or the "
            + "empty string, the accelerator is null, the shader is null, the translate vector is null, the translate "
            + "vector is not finite or scale does not represent a legal (finite) floating point number\"; for the "
            + "2020 and 2023–24 editions the Javadoc of read(InputStream, ...): \"If the InputStream is null, the "
            + "accelerator is null, [...]\"";

    static final String BVH_PARTS = "2015–2021 (Prog2 SS 2020, §3.6): \"calculateMinMax soll aus den Minimalpunkten der "
            + "zu den Objekten gehörigen BBoxes komponentweise [...] Minimum und Maximum berechnen\"; 2023–2024 (SS "
            + "2023, §4.3): \"calculateMaxOfMinPoints: This method should compute the component-wise [...] maximum of the "
            + "minimum points of all contained objects.\"; SS 2015, §4.7: calculateSplitDimension \"Deren Ergebnis ist "
            + "der Index der Achse, die beim übergebenen Vektor am größten ist.\"; distributeObjects: \"Ist die "
            + "getMin()-Ecke [...] kleiner als der Mittelpunkt [...] so wird das Objekt in die erste Unter-BVH "
            + "eingefügt, ansonsten in die zweite.\" (SS 2023: \"All objects whose minimum point is left to the line go "
            + "into the blue bounding box and all the others are put into the red\")";

    static final String BVH_BUILD = T2023 + "§4.3: \"After the build, every BVH object should either contain exactly two "
            + "BVHs or 4 or less primitive objects.\" and \"Only the first hit from the ray source with a primitive "
            + "object should be returned – as in the case without BVH.\"";

    static final String BVH_TERMINATION = T2023 + "§4.3: \"Make sure that your algorithm is terminated: You may have to add "
            + "an additional check for further subdivisions to prevent infinite recursion.\"";

    static final String SHADERS = T2023 + "§4.1: \"The simplest shader always provides a constant color\"; checkerboard: "
            + "\"x = ⌊u/s⌋ + ⌊v/s⌋. If x is even, the first shader is used, otherwise the second.\"";

    static final String PHONG = T2023 + "§4.1: \"I_Phong = I_ambient + I_diffuse + I_specular\", \"I_diffuse = Σ_{l∈L} "
            + "(c_l ∗ c_sub) k_diffuse max(0, n·v)\", \"I_specular = Σ_{l∈L} c_l k_specular max(0, r·v)^n\"; §4.2: \"If "
            + "another object is hit on the way, the light source is covered by it\"";

    static final String PICTURE = T2023 + "§1: \"In attachment 1 there is a reference image generated after implementing "
            + "all relevant parts.\"";
}
