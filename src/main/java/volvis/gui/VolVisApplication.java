package volvis.gui;

import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.event.KeyEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.lang.reflect.InvocationTargetException;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import javax.swing.JFileChooser;
import javax.swing.JFrame;
import javax.swing.JLabel;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.JTabbedPane;
import javax.swing.SwingUtilities;
import javax.swing.WindowConstants;
import volvis.render.RaycastRenderer;
import volvis.scene.Scene;
import volvis.scene.SceneIO;
import volvis.volume.ChannelCountMismatchException;
import volvis.volume.RawLayout;
import volvis.volume.Volume;
import volvis.volume.VolumeIO;

/**
 * The desktop application: the render view on the left, the Load, Raycaster, Transfer function and
 * 2D transfer function tabs on the right. It wires the model to the render worker; panels only edit
 * the model. {@code main(args)}: args[0], where given, is a volume file or a {@code .json} scene.
 */
public final class VolVisApplication {
    private final ViewerState state = new ViewerState();
    private final InteractiveSettings interactive = new InteractiveSettings();
    private final JFrame frame = new JFrame("VolVis");
    private final JLabel status = new JLabel(" ");
    private final JProgressBar progress = new JProgressBar();
    private final JProgressBar renderProgress = new JProgressBar();
    private final RecentFiles recent = RecentFiles.forUser();
    private final RaycastRendererPanel renderPanel;
    private final RaycasterPanel raycasterPanel;
    private final TransferFunctionPanel tfPanel;
    private final TransferFunction2DPanel tf2dPanel;
    private final JTabbedPane tabs = new JTabbedPane();
    private final VolumeLoader loader;
    private final RenderWorker worker;
    private final AppMenus menus;
    private final RenderFeedback feedback;
    private final InteractiveWarmUp warmUp = new InteractiveWarmUp();
    /** The renderer whose interactive path has not been warmed yet, or null. */
    private RaycastRenderer toWarm;
    /** What is remembered between launches; null where nothing is (tests' windows start from the defaults). */
    private final UserSettings settings;
    private final UnsavedChanges unsaved = new UnsavedChanges();
    private int busyCount;
    /** The volume whose gradients are being computed in the background, or null (one job per volume). */
    private Volume gradientsPending;

    /** Builds the window (on the event thread) with the ray caster. */
    public VolVisApplication() {
        this(FrameRenderer.raycaster());
    }

    /** Builds the window (on the event thread) with the given frame renderer (display tests pass a stand-in). */
    public VolVisApplication(FrameRenderer frames) {
        this(frames, null);
    }

    /**
     * Builds the window (on the event thread); with {@code settings} it opens at the remembered size and
     * remembers folder, window size, mode and transfer function when it quits.
     */
    public VolVisApplication(FrameRenderer frames, UserSettings settings) {
        this.settings = settings;
        loader = new VolumeLoader(this::showError, this::busy);
        worker = new RenderWorker(frames, this::frameDone, this::renderFailed);
        renderPanel = new RaycastRendererPanel(state);
        feedback = new RenderFeedback(status, renderProgress, renderPanel);
        raycasterPanel = new RaycasterPanel(state, interactive);
        tfPanel = new TransferFunctionPanel(state, this::showError);
        tf2dPanel = new TransferFunction2DPanel(state, this::busy);
        tabs.addTab("Load", new LoadPanel(state, this::chooseVolume, this::chooseScene));
        tabs.addTab("Raycaster", raycasterPanel);
        tabs.addTab("Transfer function", tfPanel);
        tabs.addTab("2D transfer function", tf2dPanel);
        tabs.addChangeListener(e -> {
            if (tabs.getSelectedComponent() == tf2dPanel) {
                tf2dPanel.ensureHistogram();
            }
        });
        NumberFields.configureAll(tabs);
        Tooltips.install(tabs);
        menus = new AppMenus(this);
        state.addListener(this::requestFrame);
        // The tabs scroll rather than stretch the window, so the view can keep a scene's image size.
        javax.swing.JScrollPane tabScroll = new javax.swing.JScrollPane(WindowFit.controlsFollowingWidth(tabs),
                javax.swing.ScrollPaneConstants.VERTICAL_SCROLLBAR_AS_NEEDED,
                javax.swing.ScrollPaneConstants.HORIZONTAL_SCROLLBAR_AS_NEEDED);
        tabScroll.setBorder(null);
        tabScroll.setPreferredSize(new Dimension(tabs.getPreferredSize().width + 16, 64));
        JPanel viewAndControls = WindowFit.viewBesideControls(renderPanel, tabScroll);
        JPanel bottom = new JPanel(new BorderLayout(6, 0));
        progress.setPreferredSize(new Dimension(160, 14));
        progress.setVisible(false);
        renderProgress.setPreferredSize(new Dimension(160, 14));
        JPanel bars = new JPanel(new BorderLayout(4, 0));
        bars.add(renderProgress, BorderLayout.WEST);
        bars.add(progress, BorderLayout.EAST);
        bottom.add(status, BorderLayout.CENTER);
        bottom.add(bars, BorderLayout.EAST);
        frame.setJMenuBar(menus.build());
        frame.getContentPane().add(viewAndControls, BorderLayout.CENTER);
        frame.getContentPane().add(bottom, BorderLayout.SOUTH);
        frame.setDefaultCloseOperation(WindowConstants.DO_NOTHING_ON_CLOSE);
        frame.addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosing(WindowEvent e) {
                requestQuit();
            }
        });
        FileDrop.install(frame.getRootPane(), this::openDropped);
        frame.pack();
        if (settings != null) {
            settings.windowSize().ifPresent(frame::setSize);
        }
        frame.setLocationByPlatform(true);
        WindowFit.fitToScreen(frame);
    }

    /** Starts the application; args[0], if any, is a volume or a scene to open. */
    public static void main(String[] args) {
        launch(args);
    }

    /** Starts the application on the event thread and returns it (for tests and the CLI). */
    public static VolVisApplication launch(String[] args) {
        ErrorDialogs.install();
        VolVisApplication[] app = new VolVisApplication[1];
        try {
            SwingUtilities.invokeAndWait(() -> {
                app[0] = new VolVisApplication(FrameRenderer.raycaster(), UserSettings.forUser());
                app[0].frame.setVisible(true);
                if (args.length > 0) {
                    app[0].open(Path.of(args[0]));
                }
            });
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (InvocationTargetException e) {
            throw new IllegalStateException("the window could not be created: " + e.getCause().getMessage(), e);
        }
        return app[0];
    }

    public ViewerState state() {
        return state;
    }

    public JFrame frame() {
        return frame;
    }

    public RaycastRendererPanel renderPanel() {
        return renderPanel;
    }

    public RaycasterPanel raycasterPanel() {
        return raycasterPanel;
    }

    public TransferFunctionPanel transferFunctionPanel() {
        return tfPanel;
    }

    public TransferFunction2DPanel transferFunction2DPanel() {
        return tf2dPanel;
    }

    public JTabbedPane tabs() {
        return tabs;
    }

    public RenderWorker worker() {
        return worker;
    }

    AppMenus menus() {
        return menus;
    }

    RecentFiles recent() {
        return recent;
    }

    /** Whether the scene shown was changed since it was last saved or opened. */
    public boolean hasUnsavedChanges() {
        return state.hasVolume() && unsaved.isModified(state.scene());
    }

    /** Opens a file dropped on the window, or says why it does not. */
    void openDropped(Path file) {
        if (!java.nio.file.Files.isRegularFile(file)) {
            showError("Cannot open " + file + ": it is not a file.");
        } else if (!FileFilters.opens(file)) {
            showError("Cannot open " + file.getFileName() + ": not a volume (." + String.join(", .",
                    FileFilters.volumeExtensions()) + ") or a scene (.json).");
        } else {
            open(file);
        }
    }

    /** Opens an entry of Recent files; one that has gone is reported, named, and taken off the list. */
    void openRecent(Path file) {
        if (!java.nio.file.Files.isRegularFile(file)) {
            recent.remove(file);
            menus.refreshRecent();
            showError("Cannot open " + file.getFileName() + " from Recent files: the file " + file
                    + (java.nio.file.Files.exists(file) ? " is not a regular file." : " no longer exists.")
                    + " It has been removed from the list.");
            return;
        }
        open(file);
    }

    /** Opens a scene ({@code .json}) or a volume, asking for the layout of an unnamed raw file. */
    public CompletableFuture<VolumeLoader.Loaded> open(Path file) {
        return file.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".json") ? openScene(file)
                : openVolume(file);
    }

    /** After a failed load the status line says so (the error dialog says why); what was shown stays. */
    private CompletableFuture<VolumeLoader.Loaded> reportFailure(CompletableFuture<VolumeLoader.Loaded> load, Path file) {
        return load.whenComplete((l, e) -> {
            if (e != null) {
                SwingUtilities.invokeLater(() -> feedback.say("Not loaded: " + file.getFileName()
                        + (state.volume() == null ? "" : "; still showing " + state.volume().name()), state.scene()));
            }
        });
    }

    /** Whether the status bar's render progress bar shows (for tests). */
    boolean renderProgressShown() {
        return renderProgress.isVisible();
    }

    /** The status line's text (for tests). */
    String statusText() {
        return status.getText();
    }

    public CompletableFuture<VolumeLoader.Loaded> openVolume(Path file) {
        Optional<RawLayoutDialog.RawImport> raw = Optional.empty();
        if (VolumeLoader.needsLayout(file)) {
            try {
                raw = RawLayoutDialog.ask(frame, file);
            } catch (java.io.IOException e) {
                showError(VolumeLoader.message(e));
                return CompletableFuture.failedFuture(e);
            }
            if (raw.isEmpty()) {
                return CompletableFuture.failedFuture(new java.util.concurrent.CancellationException());
            }
        }
        Optional<RawLayout> layout = raw.map(RawLayoutDialog.RawImport::layout);
        status.setText("Loading " + file.getFileName() + "…");
        Scene previous = state.scene();
        Dimension d = renderPanel.renderSize();
        // a raw file's spacing from the dialog goes into the scene, so a saved scene keeps it
        Optional<double[]> rawSpacing = raw.map(RawLayoutDialog.RawImport::spacing);
        java.util.function.Function<Volume, Scene> sceneFor = v -> {
            Scene start = rawSpacing.isEmpty()
                    ? SceneDefaults.forVolume(v, file, previous, d.width, d.height)
                    : SceneDefaults.forVolume(v.withSpacing(rawSpacing.get()), file, previous, d.width, d.height)
                            .toBuilder().spacing(rawSpacing.get()).build();
            return previous == null && settings != null ? settings.restore(start) : start;
        };
        Optional<RawLayout> chosen = layout;
        return reportFailure(loader.loadVolume(file, layout, sceneFor).thenApply(this::loaded).exceptionallyCompose(e -> {
            Throwable cause = e instanceof java.util.concurrent.CompletionException && e.getCause() != null
                    ? e.getCause() : e;
            if (cause instanceof ChannelCountMismatchException mismatch) {
                if (askSingleChannel(mismatch)) {
                    return loader.loadVolume(file, chosen, VolumeIO.ReadOptions.singleChannel(), sceneFor)
                            .thenApply(this::loaded);
                }
            }
            return CompletableFuture.failedFuture(cause);
        }), file);
    }

    /** The header contradicts its data but one channel fits exactly: ask whether to read it so. */
    private boolean askSingleChannel(ChannelCountMismatchException e) {
        String text = "<html><body style='width: 420px'>" + escapeHtml(VolumeLoader.message(e))
                + "<br><br>Read it as one channel per voxel?</body></html>";
        return JOptionPane.showConfirmDialog(frame, text, "Inconsistent volume header", JOptionPane.YES_NO_OPTION,
                JOptionPane.WARNING_MESSAGE) == JOptionPane.YES_OPTION;
    }

    private static String escapeHtml(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
    }

    public CompletableFuture<VolumeLoader.Loaded> openScene(Path file) {
        status.setText("Loading scene " + file.getFileName() + "…");
        return reportFailure(loader.loadScene(file).thenApply(l -> {
            renderPanel.setViewSize(l.scene().width(), l.scene().height());
            frame.pack(); // the layout gives the view its preferred size when the window is packed to it
            WindowFit.fitToScreen(frame);
            return loaded(l);
        }), file);
    }

    private VolumeLoader.Loaded loaded(VolumeLoader.Loaded l) {
        state.setVolume(l.volume(), l.file(), l.format(), l.scene());
        recent.add(l.file());
        menus.refreshRecent();
        menus.refreshViewPresets(l.volume().orientation());
        toWarm = InteractiveWarmUp.enabled() ? state.renderer() : null;
        frame.setTitle("VolVis — " + l.volume().name());
        feedback.say("Loaded " + describe(state.spacedVolume()), state.scene());
        unsaved.markSaved(state.scene());
        rememberFolder(l.file());
        renderPanel.followViewSize();
        return l;
    }

    /**
     * The volume as the Load tab shows it: the spacing in use (the scene's where it sets one), numbers plain, so
     * the status line and the tab agree.
     */
    static String describe(Volume v) {
        return String.format(Locale.ROOT, "%s %dx%dx%d %s spacing %s × %s × %s", v.name(), v.dimX(), v.dimY(),
                v.dimZ(), v.type().key(), AxisTicks.plain(v.spacing(0), 6), AxisTicks.plain(v.spacing(1), 6),
                AxisTicks.plain(v.spacing(2), 6));
    }

    /**
     * Writes the scene shown (the view's size) to a file: the current mode's keys and the other modes'
     * settings, so that switching mode after opening it finds them as they were.
     */
    public void saveScene(Path file) throws java.io.IOException {
        SceneIO.write(state.scene(), file, SceneIO.Keys.EVERY_MODE);
        unsaved.markSaved(state.scene());
        recent.add(file);
        menus.refreshRecent();
        rememberFolder(file);
    }

    private void rememberFolder(Path file) {
        Path folder = file.toAbsolutePath().getParent();
        if (settings != null && folder != null) {
            settings.rememberFolder(folder);
        }
    }

    void chooseVolume() {
        JFileChooser fc = FileFilters.volumeChooser(startFolder());
        if (fc.showOpenDialog(frame) == JFileChooser.APPROVE_OPTION) {
            openVolume(fc.getSelectedFile().toPath());
        }
    }

    void chooseScene() {
        JFileChooser fc = FileFilters.sceneChooser(startFolder());
        if (fc.showOpenDialog(frame) == JFileChooser.APPROVE_OPTION) {
            openScene(fc.getSelectedFile().toPath());
        }
    }

    void chooseSaveScene() {
        if (!state.hasVolume()) {
            return;
        }
        JFileChooser fc = FileFilters.sceneChooser(startFolder());
        if (fc.showSaveDialog(frame) == JFileChooser.APPROVE_OPTION) {
            Path p = withExtension(fc.getSelectedFile().toPath(), ".json");
            try {
                saveScene(p);
                feedback.say("Saved " + p, state.scene());
            } catch (java.io.IOException | RuntimeException e) {
                showError(VolumeLoader.message(e));
            }
        }
    }

    /**
     * Renders the scene shown at {@code width × height} (same framing) off the event thread and writes it as a
     * PNG; failures are reported in a dialog. The future completes when the file is written.
     */
    public CompletableFuture<Void> exportImage(Path p, int width, int height) {
        Scene shown = state.scene();
        Scene big = ImageExport.resized(shown, width, height);
        volvis.render.RaycastRenderer renderer = state.renderer();
        busy(true);
        return CompletableFuture.runAsync(() -> {
            try {
                int[] argb = renderer.render(big, volvis.render.RenderOptions.full());
                volvis.render.ImageFiles.writePng(argb, big.width(), big.height(), p);
                SwingUtilities.invokeLater(() -> feedback.say("Exported " + p, shown));
            } catch (java.io.IOException e) {
                SwingUtilities.invokeLater(() -> showError("Export failed: " + VolumeLoader.message(e)));
                throw new java.io.UncheckedIOException(e);
            } catch (RuntimeException e) {
                SwingUtilities.invokeLater(() -> showError("Export failed: " + VolumeLoader.message(e)));
                throw e;
            } finally {
                SwingUtilities.invokeLater(() -> busy(false));
            }
        });
    }

    void chooseExport() {
        if (!state.hasVolume()) {
            return;
        }
        Scene s = state.scene();
        Optional<int[]> size = ImageExport.askSize(frame, s.width(), s.height());
        if (size.isEmpty()) {
            return;
        }
        JFileChooser fc = new JFileChooser(startFolder().toFile());
        if (fc.showSaveDialog(frame) != JFileChooser.APPROVE_OPTION) {
            return;
        }
        exportImage(withExtension(fc.getSelectedFile().toPath(), ".png"), size.get()[0], size.get()[1]);
    }

    /**
     * Quits as the user asked (File › Quit, closing the window): with unsaved changes it first asks whether
     * to save them; Cancel, or a save that is cancelled or fails, keeps the window open.
     */
    void requestQuit() {
        if (hasUnsavedChanges()) {
            Object[] options = {"Save…", "Quit without saving", "Cancel"};
            int answer = JOptionPane.showOptionDialog(frame, "The scene has changed since it was last saved or opened."
                    + "\nSave it before quitting?", "Unsaved changes", JOptionPane.YES_NO_CANCEL_OPTION,
                    JOptionPane.WARNING_MESSAGE, null, options, options[0]);
            if (answer == 0) {
                chooseSaveScene();
                if (hasUnsavedChanges()) {
                    return;
                }
            } else if (answer != 1) {
                return;
            }
        }
        quit();
    }

    /** Closes the window at once, remembering the settings where this window keeps them. */
    void quit() {
        if (settings != null) {
            settings.rememberWindowSize(frame.getSize());
            if (state.hasVolume()) {
                settings.rememberScene(state.scene());
            }
        }
        worker.close();
        frame.dispose();
    }

    private Path startFolder() {
        if (state.file() != null && state.file().toAbsolutePath().getParent() != null) {
            return state.file().toAbsolutePath().getParent();
        }
        Optional<Path> last = settings == null ? Optional.empty() : settings.lastFolder();
        return last.orElse(Path.of(".").toAbsolutePath());
    }

    private static Path withExtension(Path p, String ext) {
        return p.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(ext) ? p
                : p.resolveSibling(p.getFileName() + ext);
    }

    private void requestFrame(ViewerState st, ViewerState.Change change, boolean dragging) {
        if (!st.hasVolume()) {
            return;
        }
        Scene s = st.scene();
        Volume v = st.spacedVolume();
        // precompute only what the renderer will read: huge volumes get their gradients per sample instead
        if (RaycastRenderer.usesStoredGradients(s, v) && !v.hasGradients()) {
            if (v == gradientsPending) {
                return; // its job requests a frame when it is done
            }
            gradientsPending = v;
            feedback.computingGradients(s);
            busy(true);
            CompletableFuture.runAsync(v::gradients).whenComplete((r, e) -> SwingUtilities.invokeLater(() -> {
                gradientsPending = null;
                busy(false);
                if (v == st.spacedVolume()) {
                    feedback.rendering(st.scene());
                    worker.request(st.renderer(), st.scene(), interactive.options(false), false);
                }
            }));
            return;
        }
        if (dragging && interactive.enabled()) {
            feedback.dragging(s); // drag frames are the fresh picture; they come within the drag's budget
        } else {
            feedback.rendering(s);
        }
        worker.request(st.renderer(), s, interactive.options(dragging), dragging);
    }

    private void frameDone(Frame f) {
        interactive.frameDone(f);
        renderPanel.show(f);
        raycasterPanel.showTiming(f);
        boolean upToDate = !f.interactive() && f.scene().equals(state.scene()) && !worker.hasWaitingRequest()
                && gradientsPending == null;
        if (upToDate) {
            feedback.finished();
            if (toWarm != null && toWarm == state.renderer()) {
                // after the first full frame, so that it does not wait; real work stops it
                warmUp.start(toWarm, f.scene(), interactive, worker::isBusy);
                toWarm = null;
            }
            if (busyCount == 0) {
                feedback.frameShown(String.format(Locale.ROOT, "%s, %d×%d, %d ms", f.scene().mode().key(), f.width(),
                        f.height(), f.millis()));
            }
        }
    }

    private void renderFailed(String message) {
        feedback.finished();
        status.setText("Rendering failed: " + message);
    }

    private void busy(boolean on) {
        busyCount = Math.max(0, busyCount + (on ? 1 : -1));
        progress.setIndeterminate(busyCount > 0);
        progress.setVisible(busyCount > 0);
    }

    void showError(String message) {
        status.setText(message);
        JOptionPane.showMessageDialog(frame, message, "VolVis", JOptionPane.ERROR_MESSAGE);
    }

    void undo() {
        state.undoTf();
    }

    void redo() {
        state.redoTf();
    }

    static int menuKey() {
        return java.awt.Toolkit.getDefaultToolkit().getMenuShortcutKeyMaskEx();
    }

    static int key(char c) {
        return KeyEvent.getExtendedKeyCodeForChar(c);
    }
}
