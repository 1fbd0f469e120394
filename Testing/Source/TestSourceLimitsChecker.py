"""The size-rule checker (scripts/check-source-limits.py) finds what it must find.

A tree is written in a temporary folder with one file of each kind that breaks a rule
(too long, a function too long, no header comment) next to files that keep them in
the shapes that fooled simpler matchers (class bodies, namespaces, constructors with
initialiser lists, lambdas, control blocks, braces in comments and strings); the
checker must name exactly the breaking ones and exit 1, and exit 0 on the good ones.
"""
import os
import subprocess
import sys
import tempfile

CHECKER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                       "scripts", "check-source-limits.py")


def body(n):
    return "".join("  x += %d;\n" % i for i in range(n))


GOOD_CXX = (
    "// Owns nothing; knows nothing.\n"
    "namespace\n{\nstruct Big\n{\n" + "  int a%d;\n" * 0 + "".join("  int a%d;\n" % i for i in range(200)) + "};\n}\n"
    "Foo::Foo()\n  : A(1)\n  , B{2}\n{\n" + body(140) + "}\n"
    "int Bar(int x) const\n{\n  auto f = [](int y) {\n" + body(60) + "  };\n"
    "  if (x)\n  {\n" + body(60) + "  }\n  const char* s = \"{{{{\"; // }}}}\n  return x;\n}\n")
LONG_FUNCTION_CXX = ("// Owns a long function.\nvoid Long(int x)\n{\n" + body(150) + "}\n")
LONG_FILE_GLSL = "// Owns many lines.\n" + "".join("float v%d = 1.0;\n" % i for i in range(800))
NO_HEADER_CXX = "#include <vector>\nint Short()\n{\n  return 1;\n}\n"
GOOD_PY = '"""Owns a short function."""\n\n\ndef short():\n    return 1\n'
LONG_PY = '"""Owns a long function."""\n\n\ndef long():\n' + "".join(
    "    x = %d\n" % i for i in range(150)) + "    return x\n"


def write(root, rel, text):
    path = os.path.join(root, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as fh:
        fh.write(text)


def run(root):
    p = subprocess.run([sys.executable, CHECKER, root], capture_output=True, text=True)
    return p.returncode, p.stdout


def main():
    failures = []
    with tempfile.TemporaryDirectory() as good:
        write(good, "Rendering/Good.cxx", GOOD_CXX)
        write(good, "Module/good.py", GOOD_PY)
        rc, out = run(good)
        print(out)
        if rc != 0 or "0 problem(s)" not in out:
            failures.append("good tree: expected exit 0 and no problem, got %d" % rc)
    with tempfile.TemporaryDirectory() as bad:
        write(bad, "Rendering/Long.cxx", LONG_FUNCTION_CXX)
        write(bad, "Rendering/Long.glsl", LONG_FILE_GLSL)
        write(bad, "Filters/NoHeader.cxx", NO_HEADER_CXX)
        write(bad, "Examples/long.py", LONG_PY)
        write(bad, "Testing/Ignored.cxx", LONG_FUNCTION_CXX)  # outside the checked folders
        rc, out = run(bad)
        print(out)
        expected = ["Rendering/Long.cxx:2: Long is 153 lines",
                    "Rendering/Long.glsl: 801 lines",
                    "Filters/NoHeader.cxx: no header comment",
                    "Examples/long.py:4: long is 152 lines",
                    "4 problem(s)"]
        if rc != 1:
            failures.append("bad tree: expected exit 1, got %d" % rc)
        failures += ["bad tree: missing %r" % e for e in expected if e not in out]
        if "Ignored" in out:
            failures.append("bad tree: Testing/ is not a checked folder")
    for f in failures:
        print("FAIL", f)
    print("%d passed, %d failed" % (2 + len(expected) - len(failures), len(failures)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
