package volvis.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import volvis.volume.MemoryCheck;
import volvis.volume.Phantoms;
import volvis.volume.UserText;
import volvis.volume.Volume;
import volvis.volume.VolumeIO;

/** {@code volvis generate KIND --size N|XxYxZ -o FILE.fld}: writes a synthetic test volume as an AVS field file. */
final class GenerateCommand implements Command {
    static final String USAGE = "generate KIND --size N|XxYxZ -o FILE.fld   (KIND: " + String.join(", ", Phantoms.kinds()) + ")";

    @Override
    public String name() {
        return "generate";
    }

    @Override
    public String usage() {
        return USAGE;
    }

    @Override
    public int run(List<String> tokens, PrintStream out, PrintStream err) throws IOException {
        Args args = Args.parse(tokens, Set.of("--size", "--output"), Set.of(), Map.of("-o", "--output"), USAGE);
        String kind = args.onlyPositional("KIND");
        if (!Phantoms.kinds().contains(kind)) {
            throw args.problem("unknown kind " + UserText.quote(kind) + " (expected one of " + String.join(", ", Phantoms.kinds()) + ")");
        }
        if (!args.has("--size")) {
            throw args.problem("missing --size");
        }
        int[] dims = sizeValue(args, kind);
        Path output = Path.of(args.required("--output"));
        Path name = output.getFileName();
        if (name == null || !name.toString().toLowerCase(Locale.ROOT).endsWith(".fld")) {
            throw args.problem("generate writes AVS field files: the output name must end in .fld, got " + output);
        }
        if (Files.isDirectory(output)) {
            throw args.problem("the output " + output + " is a folder, not a file name");
        }
        Path folder = output.toAbsolutePath().getParent();
        if (folder != null && !Files.isDirectory(folder)) {
            throw new NoSuchFileException(folder.toString(), null, "the output folder does not exist");
        }
        Volume volume = Phantoms.create(kind, dims[0], dims[1], dims[2]);
        VolumeIO.writeFld(volume, output);
        out.println("wrote " + output + ": " + kind + " " + volume.dimX() + " x " + volume.dimY() + " x "
                + volume.dimZ() + " " + volume.type().key() + ", values " + volume.min() + " .. " + volume.max());
        return 0;
    }

    /** {@code --size N} for an N×N×N cube, or {@code --size XxYxZ}; every side at least 2. */
    private static int[] sizeValue(Args args, String kind) {
        String v = args.required("--size");
        int[] dims;
        if (v.contains("x") || v.contains(",")) {
            dims = args.dimsValue("--size");
        } else {
            int n = args.intValue("--size", 0, 2);
            dims = new int[] {n, n, n};
        }
        for (int d : dims) {
            if (d < 2) {
                throw args.problem("--size sides must be at least 2, got " + UserText.quote(v));
            }
        }
        long voxels;
        try {
            voxels = Volume.voxelCount(dims);
        } catch (IllegalArgumentException e) {
            throw args.problem("--size " + v.trim() + ": " + e.getMessage());
        }
        long bytes = voxels * Phantoms.typeOf(kind, dims[0]).bytesPerVoxel();
        if (!MemoryCheck.fits(bytes)) {
            throw args.problem("--size " + v.trim() + " is too large for this Java heap: its voxels "
                    + MemoryCheck.shortfall(bytes));
        }
        return dims;
    }
}
