package raytracer.shade;

import static org.junit.jupiter.api.Assertions.assertDoesNotThrow;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

import raytracer.core.Shader;
import raytracer.math.Color;

@Tag("project")
class ShaderFactoryTest {

    private static final Shader RED = new SingleColor(Color.RED);

    @Test
    void createCheckerBoard_nullShader_throwsIllegalArgument() {
        assertThrows(IllegalArgumentException.class, () -> ShaderFactory.createCheckerBoard(null, RED, 1));
        assertThrows(IllegalArgumentException.class, () -> ShaderFactory.createCheckerBoard(RED, null, 1));
    }

    @Test
    void createCheckerBoard_negativeOrInvalidScale_throwsIllegalArgument() {
        assertThrows(IllegalArgumentException.class, () -> ShaderFactory.createCheckerBoard(RED, RED, -1));
        assertThrows(IllegalArgumentException.class, () -> ShaderFactory.createCheckerBoard(RED, RED, Float.NaN));
        assertThrows(IllegalArgumentException.class,
                () -> ShaderFactory.createCheckerBoard(RED, RED, Float.POSITIVE_INFINITY));
    }

    @Test
    void createCheckerBoard_zeroScale_throwsUnsupported() {
        assertThrows(UnsupportedOperationException.class, () -> ShaderFactory.createCheckerBoard(RED, RED, 0));
    }

    @Test
    void createCheckerBoard_nullAndZero_nullIsReportedFirst() {
        assertThrows(IllegalArgumentException.class, () -> ShaderFactory.createCheckerBoard(null, RED, 0));
    }

    @Test
    void createPhong_nullInnerOrAmbient_throwsIllegalArgument() {
        assertThrows(IllegalArgumentException.class, () -> ShaderFactory.createPhong(null, Color.WHITE, 1, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> ShaderFactory.createPhong(RED, null, 1, 1, 1));
    }

    @Test
    void createPhong_negativeOrInvalidCoefficient_throwsNamingIt() {
        final IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> ShaderFactory.createPhong(RED, Color.WHITE, 1, -0.5f, 1));
        assertTrue(e.getMessage().contains("specular"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> ShaderFactory.createPhong(RED, Color.WHITE, Float.NaN, 1, 1));
        assertThrows(IllegalArgumentException.class,
                () -> ShaderFactory.createPhong(RED, Color.WHITE, 1, 1, Float.NEGATIVE_INFINITY));
    }

    @Test
    void createPhong_zeroCoefficients_areAllowed() {
        assertDoesNotThrow(() -> ShaderFactory.createPhong(RED, Color.BLACK, 0, 0, 0));
    }
}
