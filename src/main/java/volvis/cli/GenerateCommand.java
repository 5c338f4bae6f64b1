package volvis.cli;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import volvis.volume.Phantoms;
import volvis.volume.Volume;
import volvis.volume.VolumeIO;

/** {@code volvis generate KIND --size N -o FILE.fld}: writes a synthetic test volume as an AVS field file. */
final class GenerateCommand implements Command {
    static final String USAGE = "generate KIND --size N -o FILE.fld   (KIND: " + String.join(", ", Phantoms.kinds()) + ")";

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
            throw args.problem("unknown kind '" + kind + "' (expected one of " + String.join(", ", Phantoms.kinds()) + ")");
        }
        if (!args.has("--size")) {
            throw args.problem("missing --size");
        }
        int size = args.intValue("--size", 0, 2);
        Path output = Path.of(args.required("--output"));
        if (!output.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".fld")) {
            throw args.problem("generate writes AVS field files: the output name must end in .fld, got " + output);
        }
        Volume volume = Phantoms.create(kind, size);
        VolumeIO.writeFld(volume, output);
        out.println("wrote " + output + ": " + kind + " " + volume.dimX() + " x " + volume.dimY() + " x "
                + volume.dimZ() + " " + volume.type().key() + ", values " + volume.min() + " .. " + volume.max());
        return 0;
    }
}
