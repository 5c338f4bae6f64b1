package volvis.gui.gl;

import com.jogamp.opengl.GL;
import com.jogamp.opengl.GL2;
import com.jogamp.opengl.GLAutoDrawable;
import com.jogamp.opengl.GLCapabilities;
import com.jogamp.opengl.GLEventListener;
import com.jogamp.opengl.GLProfile;
import com.jogamp.opengl.awt.GLJPanel;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.IntBuffer;
import java.util.concurrent.CompletableFuture;

/**
 * The only JOGL class: a GLJPanel that shows a finished ARGB image as a texture, one texel per
 * pixel, with line segments (the bounding box, in pixel coordinates) and an overlay image (the axes triad)
 * drawn over it, and the image dimmed while it is out of date. It can read
 * back what it drew, for tests and for the export of the exact view.
 */
public final class GLImageView extends GLJPanel implements GLEventListener {
    private static final long serialVersionUID = 1L;

    private int[] image;
    private int imageWidth;
    private int imageHeight;
    private boolean imageDirty;
    private float[] lines = new float[0];
    private float[] lineColor = {1f, 0.85f, 0.2f, 0.9f};
    private int texture;
    private boolean dimmed;
    /** Overlay drawn over everything, blended by its alpha (ARGB, top row first), at its pixel position; or null. */
    private int[] overlay;
    private int overlayWidth;
    private int overlayHeight;
    private int overlayX;
    private int overlayY;
    private boolean overlayDirty;
    private int overlayTexture;
    private CompletableFuture<int[]> readBack;

    public GLImageView() {
        super(capabilities());
        addGLEventListener(this);
    }

    private static GLCapabilities capabilities() {
        GLCapabilities caps = new GLCapabilities(GLProfile.get(GLProfile.GL2));
        caps.setDoubleBuffered(true);
        return caps;
    }

    /** Shows {@code argb} (row-major, top row first); called on the Swing event thread. */
    public void setImage(int[] argb, int width, int height) {
        this.image = argb;
        this.imageWidth = width;
        this.imageHeight = height;
        this.imageDirty = true;
        repaint();
    }

    /** Dims the image (a frame is being made: the picture shown is out of date); lines and overlay stay. */
    public void setDimmed(boolean dim) {
        if (dim != dimmed) {
            dimmed = dim;
            repaint();
        }
    }

    public boolean isDimmed() {
        return dimmed;
    }

    /**
     * Draws {@code argb} (straight alpha, top row first) over the view with its top-left corner at pixel (x, y) of
     * the surface, blended by its alpha; null removes it.
     */
    public void setOverlay(int[] argb, int width, int height, int x, int y) {
        this.overlay = argb;
        this.overlayWidth = width;
        this.overlayHeight = height;
        this.overlayX = x;
        this.overlayY = y;
        this.overlayDirty = true;
        repaint();
    }

    /** Segments x0 y0 x1 y1 … in image pixel coordinates (y down); empty for none. */
    public void setLines(float[] segments) {
        this.lines = segments.clone();
        repaint();
    }

    /**
     * The pixels drawn by the next display, as ARGB, row-major, top row first, surface-sized;
     * completes on the GL thread.
     */
    public CompletableFuture<int[]> readBackNextFrame() {
        CompletableFuture<int[]> f = new CompletableFuture<>();
        readBack = f;
        repaint();
        return f;
    }

    @Override
    public void init(GLAutoDrawable drawable) {
        GL2 gl = drawable.getGL().getGL2();
        int[] ids = new int[2];
        gl.glGenTextures(2, ids, 0);
        texture = ids[0];
        overlayTexture = ids[1];
        overlayDirty = overlay != null;
        gl.glClearColor(0f, 0f, 0f, 1f);
        imageDirty = image != null;
    }

    @Override
    public void display(GLAutoDrawable drawable) {
        GL2 gl = drawable.getGL().getGL2();
        int w = drawable.getSurfaceWidth();
        int h = drawable.getSurfaceHeight();
        gl.glViewport(0, 0, w, h);
        gl.glClear(GL.GL_COLOR_BUFFER_BIT);
        gl.glMatrixMode(GL2.GL_PROJECTION);
        gl.glLoadIdentity();
        gl.glOrtho(0, w, h, 0, -1, 1); // one unit per pixel, y down like the image
        gl.glMatrixMode(GL2.GL_MODELVIEW);
        gl.glLoadIdentity();
        if (image != null) {
            drawImage(gl);
            if (dimmed) {
                drawDimming(gl);
            }
        }
        drawLines(gl);
        if (overlay != null) {
            drawOverlay(gl);
        }
        CompletableFuture<int[]> f = readBack;
        if (f != null) {
            readBack = null;
            f.complete(readPixels(gl, w, h));
        }
    }

    private void drawImage(GL2 gl) {
        gl.glBindTexture(GL.GL_TEXTURE_2D, texture);
        if (imageDirty) {
            upload(gl, image, imageWidth, imageHeight);
            imageDirty = false;
        }
        drawTexture(gl, 0, 0, imageWidth, imageHeight);
    }

    /** Loads ARGB pixels into the bound texture, one texel per pixel. */
    private static void upload(GL2 gl, int[] argb, int width, int height) {
        gl.glPixelStorei(GL.GL_UNPACK_ALIGNMENT, 4);
        gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_NEAREST);
        gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_NEAREST);
        gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, GL.GL_CLAMP_TO_EDGE);
        gl.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, GL.GL_CLAMP_TO_EDGE);
        // ARGB ints are BGRA bytes in memory on little-endian machines; _REV keeps it byte-order safe
        gl.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGBA8, width, height, 0, GL.GL_BGRA,
                GL2.GL_UNSIGNED_INT_8_8_8_8_REV, IntBuffer.wrap(argb));
    }

    /** Draws the bound texture over the rectangle at (x, y), width × height. */
    private static void drawTexture(GL2 gl, float x, float y, float width, float height) {
        gl.glEnable(GL.GL_TEXTURE_2D);
        gl.glTexEnvi(GL2.GL_TEXTURE_ENV, GL2.GL_TEXTURE_ENV_MODE, GL2.GL_REPLACE);
        gl.glBegin(GL2.GL_QUADS);
        gl.glTexCoord2f(0, 0);
        gl.glVertex2f(x, y);
        gl.glTexCoord2f(1, 0);
        gl.glVertex2f(x + width, y);
        gl.glTexCoord2f(1, 1);
        gl.glVertex2f(x + width, y + height);
        gl.glTexCoord2f(0, 1);
        gl.glVertex2f(x, y + height);
        gl.glEnd();
        gl.glDisable(GL.GL_TEXTURE_2D);
    }

    private void drawDimming(GL2 gl) {
        gl.glEnable(GL.GL_BLEND);
        gl.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA);
        gl.glColor4f(0f, 0f, 0f, 0.5f);
        gl.glBegin(GL2.GL_QUADS);
        gl.glVertex2f(0, 0);
        gl.glVertex2f(imageWidth, 0);
        gl.glVertex2f(imageWidth, imageHeight);
        gl.glVertex2f(0, imageHeight);
        gl.glEnd();
        gl.glDisable(GL.GL_BLEND);
    }

    private void drawOverlay(GL2 gl) {
        gl.glBindTexture(GL.GL_TEXTURE_2D, overlayTexture);
        if (overlayDirty) {
            upload(gl, overlay, overlayWidth, overlayHeight);
            overlayDirty = false;
        }
        gl.glEnable(GL.GL_BLEND);
        gl.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA);
        drawTexture(gl, overlayX, overlayY, overlayWidth, overlayHeight);
        gl.glDisable(GL.GL_BLEND);
    }

    private void drawLines(GL2 gl) {
        if (lines.length == 0) {
            return;
        }
        gl.glEnable(GL.GL_BLEND);
        gl.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA);
        gl.glEnable(GL.GL_LINE_SMOOTH);
        gl.glLineWidth(1.2f);
        gl.glColor4fv(lineColor, 0);
        gl.glBegin(GL.GL_LINES);
        for (int i = 0; i + 3 < lines.length; i += 4) {
            gl.glVertex2f(lines[i], lines[i + 1]);
            gl.glVertex2f(lines[i + 2], lines[i + 3]);
        }
        gl.glEnd();
        gl.glDisable(GL.GL_LINE_SMOOTH);
        gl.glDisable(GL.GL_BLEND);
    }

    private static int[] readPixels(GL2 gl, int w, int h) {
        ByteBuffer buf = ByteBuffer.allocateDirect(w * h * 4).order(ByteOrder.nativeOrder());
        gl.glPixelStorei(GL.GL_PACK_ALIGNMENT, 4);
        gl.glReadPixels(0, 0, w, h, GL.GL_BGRA, GL2.GL_UNSIGNED_INT_8_8_8_8_REV, buf);
        IntBuffer ints = buf.asIntBuffer();
        int[] out = new int[w * h];
        for (int row = 0; row < h; row++) { // GL rows start at the bottom
            ints.position((h - 1 - row) * w);
            ints.get(out, row * w, w);
        }
        for (int i = 0; i < out.length; i++) {
            out[i] |= 0xFF000000;
        }
        return out;
    }

    @Override
    public void reshape(GLAutoDrawable drawable, int x, int y, int width, int height) {
        // display() sets viewport and projection from the surface size each frame
    }

    @Override
    public void dispose(GLAutoDrawable drawable) {
        if (texture != 0) {
            drawable.getGL().glDeleteTextures(2, new int[] {texture, overlayTexture}, 0);
            texture = 0;
            overlayTexture = 0;
        }
    }
}
