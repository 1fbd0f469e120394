"""Errors as one-line messages: the CLI's exception, VTK's error/warning events, and the
native stderr of readers that print instead of reporting (MetaIO).

The modules that report errors import it; it imports none of them, and knows nothing of
volumes, rendering or the command's options."""
import contextlib
import os
import re
import sys
import tempfile

PROGRAM = "preint-render"

# Exit codes: 2 for bad command lines (as argparse), 1 for bad input or a failed render.
EXIT_USAGE = 2
EXIT_FAILURE = 1


class CLIError(Exception):
    """A failure the user can act on: printed as one line, no traceback."""

    def __init__(self, message, code=EXIT_FAILURE):
        super().__init__(message)
        self.code = code


class UsageError(CLIError):
    def __init__(self, message):
        super().__init__(message, EXIT_USAGE)


# "ERROR: In file.cxx, line 12\nvtkClass (0x1234): text\n\n" (vtkErrorMacro and friends).
_VTK_MESSAGE = re.compile(
    r"^(?P<kind>ERROR|Warning|Generic Warning|Debug)?:?\s*In .*?, line \d+\s*\n"
    r"(?:(?P<cls>\w+) \(0x[0-9a-fA-F]+\): )?(?P<text>.*)$", re.S)
_LOGGER_MESSAGE = re.compile(r"(?:ERR|WARN)\|\s*(?:\w+ \(0x[0-9a-fA-F]+\): )?(?P<text>.*)")
_ANSI = re.compile(r"\x1b\[[0-9;]*m")


def one_line(vtk_text):
    """The human part of a VTK message, on one line (no file/line prefix, no address)."""
    text = _ANSI.sub("", vtk_text or "").strip()
    match = _VTK_MESSAGE.match(text)
    if match:
        text = match.group("text").strip()
    else:
        logged = _LOGGER_MESSAGE.search(text)
        if logged:
            text = logged.group("text").strip()
    # The executive appends a dump of the request: keep its first line only.
    lines = [line.strip() for line in text.splitlines() if line.strip()]
    text = lines[0] if lines else "(no message)"
    return re.sub(r"\(0x[0-9a-fA-F]+\)", "", text).strip()


class VTKMessages:
    """Collects ErrorEvent/WarningEvent from the objects it watches, and everything else VTK
    prints (objects without observers) through a vtkStringOutputWindow installed globally,
    so that nothing reaches stderr unformatted."""

    def __init__(self, warn):
        from vtkmodules.vtkCommonCore import vtkCommand, vtkOutputWindow, vtkStringOutputWindow

        self._warn = warn
        self._errors = []
        self._warnings_seen = set()
        self._observed = []
        self._command = vtkCommand
        self._window = vtkStringOutputWindow()
        self._window_read = 0
        vtkOutputWindow.SetInstance(self._window)

    def watch(self, obj):
        """Observes obj's errors and warnings (and its executive's, for an algorithm)."""
        from vtkmodules.vtkCommonCore import VTK_STRING
        from vtkmodules.util.misc import calldata_type

        @calldata_type(VTK_STRING)
        def on_error(caller, event, text):
            self._errors.append(one_line(text))

        @calldata_type(VTK_STRING)
        def on_warning(caller, event, text):
            self._warning(one_line(text))

        targets = [obj]
        if hasattr(obj, "GetExecutive"):
            targets.append(obj.GetExecutive())
        for target in targets:
            target.AddObserver(self._command.ErrorEvent, on_error)
            target.AddObserver(self._command.WarningEvent, on_warning)
            self._observed.append((target, on_error, on_warning))
        return obj

    def _warning(self, text):
        if text not in self._warnings_seen:
            self._warnings_seen.add(text)
            self._warn(text)

    def _drain_window(self):
        text = self._window.GetOutput() or ""
        text, self._window_read = text[self._window_read:], len(text)
        for block in re.split(r"\n\s*\n", text):
            if not block.strip():
                continue
            plain = _ANSI.sub("", block)
            if re.search(r"(^|\s)(ERROR|ERR\|)", plain):
                self._errors.append(one_line(plain))
            elif plain.strip():
                self._warning(one_line(plain))

    def errors(self):
        """The errors collected since the last call (and forgets them)."""
        self._drain_window()
        errors, self._errors = self._errors, []
        # The executive's "returned failure for request" only repeats the algorithm's error.
        specific = [e for e in errors if "returned failure for request" not in e]
        return specific or errors

    def check(self, context):
        """Raises CLIError("context: first error") if any error was reported."""
        errors = self.errors()
        if errors:
            raise CLIError("%s: %s" % (context, errors[0]))


class NativeStderr:
    """The text native code wrote to fd 2 inside capture_native_stderr()."""

    text = ""

    def lines(self):
        return [_ANSI.sub("", line).strip() for line in self.text.splitlines() if line.strip()]


@contextlib.contextmanager
def capture_native_stderr():
    """Redirects fd 2 (C/C++ std::cerr, printf) to a temporary file for the duration, so
    libraries that print instead of reporting (MetaIO) do not spill onto the terminal; the
    caller decides what the text means. Python's own sys.stderr is flushed first."""
    captured = NativeStderr()
    try:
        sys.stderr.flush()
        saved = os.dup(2)
    except (OSError, ValueError, AttributeError):
        yield captured
        return
    with tempfile.TemporaryFile(mode="w+b") as sink:
        os.dup2(sink.fileno(), 2)
        try:
            yield captured
        finally:
            try:
                sys.stderr.flush()
            except (OSError, ValueError):
                pass
            os.dup2(saved, 2)
            os.close(saved)
            sink.seek(0)
            captured.text = sink.read().decode("utf-8", "replace")
