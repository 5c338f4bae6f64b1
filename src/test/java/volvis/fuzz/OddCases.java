package volvis.fuzz;

import com.google.gson.JsonArray;
import com.google.gson.JsonObject;
import com.google.gson.JsonParser;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;

/**
 * The fixed cases every run includes: odd paths, output targets, option values, and the volume and scene
 * mutants issue 16 names explicitly (so that they are tried whatever the seed).
 */
final class OddCases {
    private OddCases() {
    }

    static List<CaseMaker> all() {
        List<CaseMaker> cases = new ArrayList<>();
        cases.addAll(scenePaths());
        cases.addAll(outputs());
        cases.addAll(renderOptions());
        cases.addAll(infoCommandLines());
        cases.addAll(generateCommandLines());
        cases.addAll(volumes());
        cases.addAll(scenes());
        return cases;
    }

    private static SceneMutants scenes(Path dir, String tag) {
        return new SceneMutants(new Random(tag.hashCode()), dir, tag);
    }

    /** A valid small scene with its volume pointed at {@code volume}. */
    private static CliCase sceneWithVolume(Path dir, String tag, String volume, String what, List<String> names) {
        SceneMutants m = scenes(dir, tag);
        JsonObject scene = m.smallScene();
        scene.addProperty("volume", volume);
        Voxels.write(m.sceneFile(), JsonTree.text(scene, null));
        List<String> all = new ArrayList<>(names);
        all.add(tag + ".json");
        return new CliCase("scene-path", what, List.of("render", m.sceneFile().toString(), "-o",
                dir.resolve(tag + ".png").toString()), all, null).expectingError(true);
    }

    private static CliCase renderScenePath(Path dir, String tag, Path scene, String what) {
        return new CliCase("scene-path", what, List.of("render", scene.toString(), "-o", dir.resolve(tag + ".png").toString()),
                List.of(scene.getFileName() == null ? scene.toString() : scene.getFileName().toString()), null)
                .expectingError(true);
    }

    private static List<CaseMaker> scenePaths() {
        return List.of(
                (dir, tag) -> {
                    Files.createDirectories(dir.resolve("folder"));
                    return sceneWithVolume(dir, tag, dir.resolve("folder").toString(), "volume is a folder", List.of("folder"));
                },
                (dir, tag) -> sceneWithVolume(dir, tag, "/dev/zero", "volume is /dev/zero", List.of("/dev/zero")),
                (dir, tag) -> sceneWithVolume(dir, tag, "/proc/self/mem", "volume is /proc/self/mem", List.of("/proc/self/mem")),
                (dir, tag) -> {
                    Path fifo = dir.resolve(tag + "_fifo.fld");
                    return SpecialFiles.mkfifo(fifo) ? sceneWithVolume(dir, tag, fifo.toString(), "volume is a FIFO",
                            List.of(fifo.getFileName().toString())).withOnTimeout(SpecialFiles.unblockReader(fifo)) : null;
                },
                (dir, tag) -> sceneWithVolume(dir, tag, dir.resolve("missing.fld").toString(), "volume does not exist",
                        List.of("missing.fld")),
                (dir, tag) -> sceneWithVolume(dir, tag, "", "volume is the empty string", List.of()),
                (dir, tag) -> sceneWithVolume(dir, tag, "nope/vol_16x16x16.raw", "volume is a missing relative path",
                        List.of("vol_16x16x16.raw")),
                (dir, tag) -> sceneWithVolume(dir, tag, "a\u0000b.fld", "volume path holds a NUL character", List.of("b.fld")),
                (dir, tag) -> sceneWithVolume(dir, tag, dir.resolve(tag + ".json").toString(), "volume is the scene file itself",
                        List.of()),
                (dir, tag) -> {
                    Voxels.write(dir.resolve("notes.txt"), "just some text\n");
                    return sceneWithVolume(dir, tag, dir.resolve("notes.txt").toString(), "volume is a text file",
                            List.of("notes.txt"));
                },
                (dir, tag) -> {
                    Path fifo = dir.resolve(tag + "_scene.json");
                    return SpecialFiles.mkfifo(fifo) ? renderScenePath(dir, tag, fifo, "the scene file is a FIFO")
                            .withOnTimeout(SpecialFiles.unblockReader(fifo)) : null;
                },
                (dir, tag) -> {
                    Path folder = Files.createDirectories(dir.resolve(tag + "_folder.json"));
                    return renderScenePath(dir, tag, folder, "the scene file is a folder");
                },
                (dir, tag) -> renderScenePath(dir, tag, Path.of("/dev/null"), "the scene file is /dev/null"),
                (dir, tag) -> renderScenePath(dir, tag, dir.resolve(tag + "_missing.json"), "the scene file does not exist"),
                (dir, tag) -> {
                    Path loop = dir.resolve(tag + "_loop.json");
                    return SpecialFiles.symlink(loop, loop) ? renderScenePath(dir, tag, loop, "the scene file is a symlink loop")
                            : null;
                },
                (dir, tag) -> {
                    Path scene = dir.resolve(tag + "_latin1.json");
                    Voxels.write(scene, "{\"volume\": \"caf\u00e9.fld\"}".getBytes(StandardCharsets.ISO_8859_1));
                    return renderScenePath(dir, tag, scene, "the scene file is not UTF-8");
                });
    }

    /** A valid scene rendered to {@code output}. */
    private static CliCase renderTo(Path dir, String tag, String output, String what, List<String> names) {
        SceneMutants m = scenes(dir, tag);
        Voxels.write(m.sceneFile(), JsonTree.text(m.smallScene(), null));
        return new CliCase("output", what, List.of("render", m.sceneFile().toString(), "-o", output), names, null)
                .expectingError(true);
    }

    private static List<CaseMaker> outputs() {
        return List.of(
                (dir, tag) -> renderTo(dir, tag, "/", "-o /", List.of("/")),
                (dir, tag) -> renderTo(dir, tag, dir.resolve("missing/out.png").toString(), "-o into a missing folder",
                        List.of("missing")),
                (dir, tag) -> {
                    Path link = dir.resolve(tag + "_full.png");
                    return Files.exists(Path.of("/dev/full")) && SpecialFiles.symlink(link, Path.of("/dev/full"))
                            ? renderTo(dir, tag, link.toString(), "-o a .png symlink to /dev/full (disk full)",
                                    List.of(link.getFileName().toString())).expectingError(false) // a writer may replace the link
                            : null;
                },
                (dir, tag) -> {
                    Path folder = Files.createDirectories(dir.resolve(tag + "_folder.png"));
                    return renderTo(dir, tag, folder.toString(), "-o an existing folder named .png",
                            List.of(folder.getFileName().toString()));
                },
                (dir, tag) -> renderTo(dir, tag, "", "-o ''", List.of()),
                (dir, tag) -> renderTo(dir, tag, dir.resolve(tag + ".txt").toString(), "-o a .txt file",
                        List.of(tag + ".txt")),
                (dir, tag) -> {
                    Voxels.write(dir.resolve("plain"), "a file, not a folder");
                    return renderTo(dir, tag, dir.resolve("plain/out.png").toString(), "-o below a plain file",
                            List.of("plain"));
                });
    }

    private static CaseMaker renderWith(String what, String option, String... extra) {
        return (dir, tag) -> {
            SceneMutants m = scenes(dir, tag);
            Voxels.write(m.sceneFile(), JsonTree.text(m.smallScene(), null));
            List<String> args = new ArrayList<>(List.of("render", m.sceneFile().toString(), "-o",
                    dir.resolve(tag + ".png").toString()));
            args.addAll(List.of(extra));
            return new CliCase("options", what, args, List.of(), option).expectingError(true);
        };
    }

    private static List<CaseMaker> renderOptions() {
        return List.of(
                renderWith("--threads 0", "--threads", "--threads", "0"),
                renderWith("--threads -1", "--threads", "--threads", "-1"),
                renderWith("--threads abc", "--threads", "--threads", "abc"),
                renderWith("--threads 99999999999", "--threads", "--threads", "99999999999"),
                renderWith("--threads ''", "--threads", "--threads", ""),
                renderWith("--threads without a value", "--threads", "--threads"),
                renderWith("--repeat 0", "--repeat", "--repeat", "0"),
                renderWith("--early-termination NaN", "--early-termination", "--early-termination", "NaN"),
                renderWith("--early-termination 0", "--early-termination", "--early-termination", "0"),
                renderWith("--early-termination 0x1p-1 (hex float)", "--early-termination", "--early-termination", "0x1p-1"),
                renderWith("unknown option --bogus", "--bogus", "--bogus"),
                renderWith("unknown option -x", "-x", "-x", "1"),
                renderWith("a second scene argument", null, "other.json"));
    }

    /** {@code info} on a 12×10×8 uint8 headerless file with extra arguments. */
    private static CaseMaker info(String what, String key, boolean expectError, String... options) {
        return (dir, tag) -> {
            Path raw = dir.resolve(tag + "_plain.bin");
            Voxels.write(raw, new byte[12 * 10 * 8]);
            List<String> args = new ArrayList<>(List.of("info", raw.toString()));
            args.addAll(List.of(options));
            return new CliCase("info-cli", what, args, key == null ? List.of(raw.getFileName().toString()) : List.of(), key)
                    .expectingError(expectError);
        };
    }

    private static CaseMaker infoOn(String what, Path file) {
        return (dir, tag) -> new CliCase("info-cli", what, List.of("info", file.toString()),
                List.of(file.toString()), null).expectingError(true);
    }

    private static List<CaseMaker> infoCommandLines() {
        return List.of(
                info("--offset 9223372036854775807", null, true, "--dims", "12,10,8", "--offset", "9223372036854775807"),
                info("--offset 9223372036854775000", null, true, "--dims", "12,10,8", "--offset", "9223372036854775000"),
                info("--offset -1", "--offset", true, "--dims", "12,10,8", "--offset", "-1"),
                info("--offset 1e3", "--offset", true, "--dims", "12,10,8", "--offset", "1e3"),
                info("--offset 0x10", "--offset", true, "--dims", "12,10,8", "--offset", "0x10"),
                info("--dims 0,1,1", "--dims", true, "--dims", "0,1,1"),
                info("--dims 2147483647 cubed", null, true, "--dims", "2147483647,2147483647,2147483647"),
                info("--dims 1024 cubed uint16 (8 GiB claimed)", null, true, "--dims", "1024,1024,1024", "--type", "uint16"),
                info("--dims 12,10", "--dims", true, "--dims", "12,10"),
                info("--dims a,b,c", "--dims", true, "--dims", "a,b,c"),
                info("--dims 12,10,8,2", "--dims", true, "--dims", "12,10,8,2"),
                info("--dims 12,10,8 --type float", "--type", true, "--dims", "12,10,8", "--type", "float"),
                info("--dims 12,10,8 --endian middle", "--endian", true, "--dims", "12,10,8", "--endian", "middle"),
                info("--offset without --dims", "--dims", true, "--offset", "4"),
                info("unknown option --bogus", "--bogus", true, "--bogus"),
                info("a second FILE", null, true, "second.raw"),
                info("--dims 12x10x8 (valid)", null, false, "--dims", "12x10x8"),
                infoOn("info on /dev/zero", Path.of("/dev/zero")),
                infoOn("info on /dev/null", Path.of("/dev/null")),
                infoOn("info on /proc/self/mem", Path.of("/proc/self/mem")),
                infoOn("info on /", Path.of("/")),
                (dir, tag) -> {
                    Path fifo = dir.resolve(tag + ".fld");
                    return SpecialFiles.mkfifo(fifo) ? new CliCase("info-cli", "info on a FIFO", List.of("info", fifo.toString()),
                            List.of(fifo.getFileName().toString()), null).expectingError(true)
                            .withOnTimeout(SpecialFiles.unblockReader(fifo)) : null;
                },
                (dir, tag) -> new CliCase("info-cli", "info without FILE", List.of("info"), List.of(), "FILE")
                        .expectingError(true),
                (dir, tag) -> new CliCase("cli", "unknown top-level option", List.of("--bogus"), List.of(), "--bogus")
                        .expectingError(true),
                (dir, tag) -> new CliCase("cli", "empty command word", List.of(""), List.of(), null).expectingError(true));
    }

    private static CaseMaker generate(String what, String key, String... args) {
        return (dir, tag) -> {
            List<String> all = new ArrayList<>(List.of("generate"));
            for (String a : args) {
                all.add(a.replace("OUT", dir.resolve(tag).toString()));
            }
            return new CliCase("generate", what, all, key == null ? List.of(tag) : List.of(), key).expectingError(true);
        };
    }

    private static List<CaseMaker> generateCommandLines() {
        return List.of(
                generate("--size 0", "--size", "sphere", "--size", "0", "-o", "OUT.fld"),
                generate("--size 1", "--size", "sphere", "--size", "1", "-o", "OUT.fld"),
                generate("--size -5", "--size", "sphere", "--size", "-5", "-o", "OUT.fld"),
                generate("--size abc", "--size", "sphere", "--size", "abc", "-o", "OUT.fld"),
                generate("--size 100000", "--size", "sphere", "--size", "100000", "-o", "OUT.fld"),
                generate("--size 2x2x2x2", "--size", "sphere", "--size", "2x2x2x2", "-o", "OUT.fld"),
                generate("--size 2147483647x2x2", "--size", "ramp", "--size", "2147483647x2x2", "-o", "OUT.fld"),
                generate("unknown kind", "bogus", "bogus", "--size", "8", "-o", "OUT.fld"),
                generate("-o a .txt", null, "sphere", "--size", "8", "-o", "OUT.txt"),
                generate("-o into a missing folder", null, "sphere", "--size", "8", "-o", "OUT/missing/x.fld"),
                (dir, tag) -> new CliCase("generate", "generate -o /", List.of("generate", "sphere", "--size", "8", "-o", "/"),
                        List.of("/"), null).expectingError(true),
                (dir, tag) -> {
                    Path link = dir.resolve(tag + "_full.fld");
                    return Files.exists(Path.of("/dev/full")) && SpecialFiles.symlink(link, Path.of("/dev/full"))
                            ? new CliCase("generate", "generate -o a .fld symlink to /dev/full (disk full)",
                                    List.of("generate", "sphere", "--size", "8", "-o", link.toString()),
                                    List.of(link.getFileName().toString()), null).expectingError(true)
                            : null;
                });
    }

    /** A file with {@code header} (ISO-8859-1) then {@code data}, and the info command on it. */
    private static CaseMaker volume(String name, String what, boolean expectError, String header, byte[] data) {
        return (dir, tag) -> {
            Path file = dir.resolve(tag + "_" + name);
            Voxels.write(file, Voxels.concat(header.getBytes(StandardCharsets.ISO_8859_1), data));
            return new CliCase("volume-fixed", what, List.of("info", file.toString()), List.of(file.getFileName().toString()),
                    null).expectingError(expectError);
        };
    }

    private static String fld(String dims, String data, String extents) {
        String[] d = dims.split(" ");
        return "# AVS field file\nndim=3\ndim1=" + d[0] + "\ndim2=" + d[1] + "\ndim3=" + d[2]
                + "\nnspace=3\nveclen=1\ndata=" + data + "\nfield=uniform\n" + extents + "\f\f";
    }

    private static String mha(String extra) {
        return "ObjectType = Image\nNDims = 3\nDimSize = 12 10 8\nElementType = MET_USHORT\n" + extra
                + "ElementDataFile = LOCAL\n";
    }

    private static List<CaseMaker> volumes() {
        byte[] v16 = Voxels.uint16(12, 10, 8);
        String ok = "min_ext=0 0 0\nmax_ext=11 9 7\n";
        return List.of(
                volume("hex.fld", "fld max_ext with hex floats 0x1p3", true, fld("12 10 8", "short",
                        "min_ext=0 0 0\nmax_ext=0x1p3 0x1p3 0x1p3\n"), v16),
                volume("suffix.fld", "fld max_ext '11d 9f 7'", true, fld("12 10 8", "short", "min_ext=0 0 0\nmax_ext=11d 9f 7\n"), v16),
                volume("huge_ext.fld", "fld max_ext 1e308 -1e308 (extent overflows)", false, fld("12 10 8", "short",
                        "min_ext=-1e308 0 0\nmax_ext=1e308 9 7\n"), v16),
                volume("subnormal.fld", "fld max_ext 1e-320 (subnormal spacing)", false, fld("12 10 8", "short",
                        "min_ext=0 0 0\nmax_ext=1e-320 9 7\n"), v16),
                volume("swapped.fld", "fld max_ext < min_ext", false, fld("12 10 8", "short", "min_ext=11 9 7\nmax_ext=0 0 0\n"), v16),
                volume("1024.fld", "fld claims 1024^3 uint16 over 1920 bytes", true, fld("1024 1024 1024", "short", ok), v16),
                volume("2g.fld", "fld dims 2147483647 x 1 x 1", true, fld("2147483647 1 1", "short", ok), v16),
                volume("one.fld", "fld one-voxel axis (valid for info)", false, fld("12 10 1", "short", "min_ext=0 0 0\nmax_ext=11 9 0\n"), Voxels.uint16(12, 10, 1)),
                volume("binary.fld", "fld with a 100 KB binary header line", true, fld("12 10 8", "short", ok)
                        .replace("ndim=3\n", "ndim=3\n" + binary(100_000) + "\n"), v16),
                volume("headersize.mha", "mha HeaderSize 9223372036854775807", true, mha("HeaderSize = 9223372036854775807\n"), v16),
                volume("headersize2.mha", "mha HeaderSize 9223372036854775000", true, mha("HeaderSize = 9223372036854775000\n"), v16),
                volume("inf.mha", "mha ElementSpacing 1e308 1e308 1e308 (extent overflows to Infinity)", false,
                        mha("ElementSpacing = 1e308 1e308 1e308\n"), v16),
                volume("hex.mha", "mha ElementSpacing 0x1p3 1 1", true, mha("ElementSpacing = 0x1p3 1 1\n"), v16),
                volume("after.mha", "mha with a field after ElementDataFile", true, mha("") + "DimSize = 16 16 16\n", v16),
                volume("binary.mha", "mha with a 100 KB binary header line", true, binary(100_000) + "\n" + mha(""), v16),
                volume("magic.nrrd", "NRRD0009 magic", true, "NRRD0009\ntype: ushort\ndimension: 3\nsizes: 12 10 8\n"
                        + "endian: little\nencoding: raw\n\n", v16),
                volume("inf.nrrd", "nrrd space directions of length 1e308*sqrt2 (Infinity)", false, "NRRD0004\ntype: ushort\n"
                        + "dimension: 3\nsizes: 12 10 8\nendian: little\nencoding: raw\nspace directions: (1e308,1e308,0) (0,1,0) (0,0,1)\n\n",
                        v16),
                volume("hex.nrrd", "nrrd spacings 0x1p3 1 1", true, "NRRD0004\ntype: ushort\ndimension: 3\nsizes: 12 10 8\n"
                        + "endian: little\nencoding: raw\nspacings: 0x1p3 1 1\n\n", v16),
                volume("skip.nrrd", "nrrd byte skip 9223372036854775807", true, "NRRD0004\ntype: ushort\ndimension: 3\n"
                        + "sizes: 12 10 8\nendian: little\nencoding: raw\nbyte skip: 9223372036854775807\n\n", v16),
                volume("trailing.nrrd", "nrrd gzip with bytes after the gzip stream", true, "NRRD0004\ntype: ushort\n"
                        + "dimension: 3\nsizes: 12 10 8\nendian: little\nencoding: gzip\n\n",
                        Voxels.concat(Voxels.gzip(v16), "junk after the stream".getBytes(StandardCharsets.US_ASCII))),
                volume("bomb.nrrd", "nrrd gzip claiming 1024^3 ushort, holding 1920 bytes", true, "NRRD0004\ntype: ushort\n"
                        + "dimension: 3\nsizes: 1024 1024 1024\nendian: little\nencoding: gzip\n\n", Voxels.gzip(v16)),
                volume("v_23x43x48x2.raw", "4-D raw name v_23x43x48x2.raw", true, "", new byte[23 * 43 * 48 * 2]),
                volume("v_1024x1024x1024_uint16.raw", "raw named 1024^3 uint16 holding 1920 bytes", true, "", v16),
                volume("dat.dat", ".dat header 65535^3", true, "", Voxels.concat(new byte[] {-1, -1, -1, -1, -1, -1}, v16)));
    }

    private static String binary(int length) {
        Random r = new Random(length);
        StringBuilder s = new StringBuilder(length);
        for (int i = 0; i < length; i++) {
            char c = (char) r.nextInt(256);
            s.append(c == '\n' || c == '\f' ? 'x' : c);
        }
        return s.toString();
    }

    /** A valid small scene with one key replaced. */
    private static CaseMaker scene(String what, String key, boolean expectError, String path, String json) {
        return (dir, tag) -> {
            SceneMutants m = scenes(dir, tag);
            JsonObject scene = m.smallScene();
            JsonTree.set(scene, List.of(path.split("\\.")), JsonParser.parseString(json));
            return m.render(what, JsonTree.text(scene, null), key, expectError);
        };
    }

    private static List<CaseMaker> scenes() {
        return List.of(
                scene("step 1e-300", "step", true, "step", "1e-300"),
                scene("step 1e-320", "step", true, "step", "1e-320"),
                scene("step 1e-6 (2.6e7 samples a ray)", "step", true, "step", "1e-6"),
                scene("step 1e-3 (a long but legitimate render)", "step", false, "step", "1e-3"),
                scene("spacing [1e308, 1e308, 1e308]", "spacing", false, "spacing", "[1e308, 1e308, 1e308]"),
                scene("spacing [1e-300, 1e-300, 1e-300]", "spacing", false, "spacing", "[1e-300, 1e-300, 1e-300]"),
                (dir, tag) -> {
                    SceneMutants m = scenes(dir, tag);
                    JsonObject scene = m.smallScene();
                    scene.remove("step");
                    scene.add("spacing", JsonParser.parseString("[1e-300, 1, 1]"));
                    return m.render("spacing [1e-300, 1, 1] without step (default step = 1e-300)", JsonTree.text(scene, null),
                            "spacing", false);
                },
                scene("image [16384, 16385]", "image", true, "image", "[16384, 16385]"),
                scene("view.zoom 1e-300", "zoom", false, "view.zoom", "1e-300"),
                scene("view.zoom 1e308", "zoom", false, "view.zoom", "1e308"),
                (dir, tag) -> {
                    SceneMutants m = scenes(dir, tag);
                    JsonObject scene = m.smallScene();
                    scene.addProperty("mode", "composite");
                    JsonArray tf = new JsonArray();
                    for (int i = 0; i < 200_000; i++) {
                        tf.add(JsonParser.parseString("{\"value\": " + i * 0.02 + ", \"color\": [1, 0.5, 0.25], \"opacity\": "
                                + (i % 100) / 1000.0 + "}"));
                    }
                    scene.add("transferFunction", tf);
                    return m.render("a transfer function of 200000 points", JsonTree.text(scene, null), null, false);
                },
                (dir, tag) -> {
                    SceneMutants m = scenes(dir, tag);
                    String text = JsonTree.text(m.smallScene(), null);
                    return m.render("a 20 MB scene (valid, padded with spaces)", "{" + " ".repeat(20 << 20) + text.substring(1),
                            null, false);
                },
                (dir, tag) -> {
                    SceneMutants m = scenes(dir, tag);
                    return m.render("a scene with a UTF-8 byte-order mark (valid)", "\uFEFF" + JsonTree.text(m.smallScene(), null),
                            null, false);
                });
    }
}
