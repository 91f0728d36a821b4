package raytracer.bench;

import java.util.List;
import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;

import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;

import raytracer.compile.CompiledScene;
import raytracer.core.Hit;
import raytracer.core.PerspectiveCamera;
import raytracer.core.def.SimpleAccelerator;
import raytracer.core.def.StandardObj;
import raytracer.core.def.StandardScene;
import raytracer.engine.Query;
import raytracer.kernel.BoxKernel;
import raytracer.kernel.PlaneKernel;
import raytracer.kernel.SphereKernel;
import raytracer.kernel.TriangleKernel;
import raytracer.math.Color;
import raytracer.math.Point;
import raytracer.math.Ray;
import raytracer.math.Vec3;
import raytracer.mesh.SubdividedOctahedron;
import raytracer.primitive.MeshPrimitive;
import raytracer.shade.SingleColor;

/**
 * Nanoseconds per intersection test of each kernel, over 1,024 seeded rays (about half hits), run by
 * {@code mvn -B -ntp test-compile exec:exec@jmh}. With {@code -prof gc} it also shows that the tests
 * allocate nothing.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
public class KernelBenchmark {

    private static final int RAYS = 1024;
    private final float[] rays = new float[6 * RAYS];
    private final float[] triangle = { -1, -1, 5, 1, -1, 5, 0, 1, 5 };
    private final float[] box = { -1, -1, 4, 1, 1, 6 };
    private final float[] out = new float[3];
    private final TriangleKernel.PreparedRay prepared = new TriangleKernel.PreparedRay();
    private int next;
    /** A closed 32,768-triangle mesh around the rays' targets, compiled, for whole searches. */
    private CompiledScene mesh;
    private Query query;
    private Ray[] meshRays;

    @Setup
    public void setUp() {
        final SimpleAccelerator accel = new SimpleAccelerator();
        accel.add(new StandardObj(new MeshPrimitive(SubdividedOctahedron.generate(6, d -> 3 + 0.3 * d[0] * d[1])),
                new SingleColor(Color.WHITE)));
        mesh = CompiledScene.of(new StandardScene(new PerspectiveCamera(Point.ORIGIN, Vec3.Z, Vec3.Y, 1, 1, 1), List.of(),
                accel));
        query = mesh.shapes().query();
        final SplittableRandom aim = new SplittableRandom(2);
        meshRays = new Ray[RAYS];
        for (int i = 0; i < RAYS; i++) {
            final Point o = new Point((float) aim.nextDouble(-8, 8), (float) aim.nextDouble(-8, 8), -10);
            meshRays[i] = new Ray(o, new Point((float) aim.nextDouble(-4, 4), (float) aim.nextDouble(-4, 4), 0).sub(o)
                    .normalized());
        }
        final SplittableRandom random = new SplittableRandom(1);
        for (int i = 0; i < RAYS; i++) {
            final float tx = (float) random.nextDouble(-1.5, 1.5), ty = (float) random.nextDouble(-1.5, 1.5);
            final float n = (float) Math.sqrt(tx * tx + ty * ty + 25);
            rays[6 * i + 3] = tx / n;
            rays[6 * i + 4] = ty / n;
            rays[6 * i + 5] = 5 / n;
        }
    }

    private int ray() {
        next = (next + 1) & (RAYS - 1);
        return 6 * next;
    }

    @Benchmark
    public float sphere() {
        final int r = ray();
        return SphereKernel.intersect(rays[r], rays[r + 1], rays[r + 2], rays[r + 3], rays[r + 4], rays[r + 5], 0, 0, 5, 1,
                0, Float.POSITIVE_INFINITY);
    }

    @Benchmark
    public float plane() {
        final int r = ray();
        return PlaneKernel.intersect(rays[r], rays[r + 1], rays[r + 2], rays[r + 3], rays[r + 4], rays[r + 5], 0, 0, 5, 0,
                0.3f, -0.95393920f, 0, Float.POSITIVE_INFINITY);
    }

    @Benchmark
    public boolean triangle() {
        final int r = ray();
        prepared.set(rays[r], rays[r + 1], rays[r + 2], rays[r + 3], rays[r + 4], rays[r + 5]);
        return TriangleKernel.intersect(prepared, triangle, 0, 0, Float.POSITIVE_INFINITY, out);
    }

    /** A first-blocker search through the compiled mesh: allocates nothing. */
    @Benchmark
    public boolean meshOcclusion() {
        final int r = ray();
        return mesh.shapes().any(query.set(rays[r], rays[r + 1], rays[r + 2] - 10, rays[r + 3], rays[r + 4],
                rays[r + 5]), 0, Float.POSITIVE_INFINITY);
    }

    /** A nearest-hit search through the compiled mesh, as the engine runs it: allocates nothing. */
    @Benchmark
    public boolean meshNearest() {
        final int r = ray();
        return mesh.shapes().nearest(query.set(rays[r], rays[r + 1], rays[r + 2] - 10, rays[r + 3], rays[r + 4],
                rays[r + 5]), 0, Float.POSITIVE_INFINITY);
    }

    /** A nearest-hit query as the course API asks it, with the hit record built for the nearest hit. */
    @Benchmark
    public Hit meshCourseHit() {
        return mesh.hit(meshRays[ray() / 6]);
    }

    @Benchmark
    public boolean box() {
        final int r = ray();
        final float ix = 1 / rays[r + 3], iy = 1 / rays[r + 4], iz = 1 / rays[r + 5];
        return BoxKernel.hits(box, 0, ix < 0 ? 3 : 0, iy < 0 ? 4 : 1, iz < 0 ? 5 : 2, rays[r], rays[r + 1], rays[r + 2], ix,
                iy, iz, 0, Float.POSITIVE_INFINITY);
    }
}
