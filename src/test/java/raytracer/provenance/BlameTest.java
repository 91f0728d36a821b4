package raytracer.provenance;

import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.concurrent.ExecutionException;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

@Tag("project")
class BlameTest {

    @Test
    void describe_workerFailureWrapped_saysTheCause() {
        final ExecutionException wrapped = new ExecutionException(new NullPointerException("BVH.hit returned null"));

        final String said = Blame.describe(wrapped);

        assertTrue(said.startsWith("java.lang.NullPointerException: BVH.hit returned null"), said);
    }
}
