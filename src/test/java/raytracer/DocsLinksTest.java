package raytracer;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/** The README and the pages of docs/ link only to files that are there. */
@Tag("project")
class DocsLinksTest {

    private static final Pattern LINK = Pattern.compile("\\]\\(([^)#\\s]+)(#[^)]*)?\\)");

    private static List<Path> pages() throws IOException {
        final List<Path> pages = new ArrayList<>(List.of(Path.of("README.md")));
        try (Stream<Path> docs = Files.walk(Path.of("docs"))) {
            docs.filter(p -> p.toString().endsWith(".md")).forEach(pages::add);
        }
        return pages;
    }

    @Test
    void relativeLinks_nameFilesThatExist() throws IOException {
        final List<String> broken = new ArrayList<>();
        int links = 0;
        for (final Path page : pages()) {
            final Matcher m = LINK.matcher(Files.readString(page));
            while (m.find()) {
                final String target = m.group(1);
                if (target.contains("://"))
                    continue;
                links++;
                if (!Files.exists(page.toAbsolutePath().getParent().resolve(target)))
                    broken.add(page + " -> " + target);
            }
        }

        assertTrue(links > 20, "found only " + links + " links");
        assertEquals(List.of(), broken);
    }
}
