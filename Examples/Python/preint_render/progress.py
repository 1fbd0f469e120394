"""One progress line on stderr that rewrites itself ("\\r"), then ends with a newline.

Knows only stderr and the clock: nothing of VTK or of what it reports."""
import os
import sys
import time


ACTIVE = []  # the live Progress, so that an error message can clear its line first


def clear_active():
    for progress in ACTIVE:
        progress.clear()


class Progress:
    """Writes to a private duplicate of stderr, so the line still reaches the terminal while
    the native stderr (fd 2) is captured (see messages.capture_native_stderr)."""

    def __init__(self, enabled=True, min_interval=0.1):
        self.enabled = enabled
        self.min_interval = min_interval
        self._width = 0
        self._last = 0.0
        self._step = None
        ACTIVE[:] = [self]
        try:
            self._stream = os.fdopen(os.dup(sys.stderr.fileno()), "w", buffering=1)
        except (OSError, ValueError, AttributeError):
            self._stream = sys.stderr

    def update(self, text, fraction=None, force=False):
        """Rewrites the line: at most every min_interval seconds, unless forced or `fraction`
        (0..1) reached a new tenth, so that short jobs still show their steps."""
        if not self.enabled:
            return
        now = time.monotonic()
        step = None if fraction is None else int(10 * fraction + 1e-9)
        if not force and now - self._last < self.min_interval and (
                step is None or step == self._step):
            return
        self._last = now
        self._step = step
        pad = max(0, self._width - len(text))
        self._stream.write("\r" + text + " " * pad)
        self._stream.flush()
        self._width = len(text)

    def done(self, text):
        """Writes the final state of the line and ends it."""
        if not self.enabled:
            return
        self.update(text, force=True)
        self._stream.write("\n")
        self._stream.flush()
        self._width = 0

    def clear(self):
        """Erases an unfinished line (before an error message)."""
        if self.enabled and self._width:
            self._stream.write("\r" + " " * self._width + "\r")
            self._stream.flush()
            self._width = 0

    def write_line(self, text):
        """A whole line (warnings) without breaking an unfinished progress line."""
        self.clear()
        self._stream.write(text + "\n")
        self._stream.flush()
