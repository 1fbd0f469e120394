"""Examples/Python/channels.py at a small size: it runs, writes its picture, and the
3-channel row shows what the example claims (ours at the defaults well above VTK's ray
caster at the same sampling, both against VTK at 1/20 voxel); the RGBA row renders close
to the converged picture, and so does the CT with a label map."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "Examples", "Python"))

import channels  # noqa: E402


def main():
    out = os.path.join(os.environ.get("PREINTEGRATION_TEMP_DIR", "."), "channels.png")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    psnrs = channels.run(out, size=128, n=64)
    ours, same = psnrs["3 channels"]
    rgba, _ = psnrs["RGBA"]
    labels, _ = psnrs["CT, label map"]
    ok = (os.path.getsize(out) > 10000 and ours >= same + 10.0 and ours >= 42.0 and
          rgba >= 42.0 and labels >= 45.0)
    print("%s: 3 channels ours %.2f dB vs VTK at the same sampling %.2f; RGBA %.2f; CT with "
          "a label map %.2f; %s" % ("ok" if ok else "FAILED", ours, same, rgba, labels, out))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
