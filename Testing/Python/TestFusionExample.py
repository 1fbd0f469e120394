"""Examples/Python/fusion.py at a small size: it runs, writes its picture, and shows what
it claims: the vtkMultiVolume scene (the mapper --mapper auto picks: ours when it takes a
vtkMultiVolume, else VTK's ray caster) close to the mixed-media reference (>= 45 dB), and
the same volumes as plain vtkVolumes in one renderer, one composited over the other,
clearly off it where the CT and the overlay intersect (>= 10 dB worse)."""
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "Examples", "Python"))

import fusion  # noqa: E402


def main():
    out = os.path.join(os.environ.get("PREINTEGRATION_TEMP_DIR", "."), "fusion.png")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    psnrs = fusion.run(out, size=96, n=48)
    fused = psnrs["CT + PET"]
    chans = psnrs["6 channels"]
    ok = (os.path.getsize(out) > 10000 and fused["multi"] >= 45.0
          and fused["multi"] >= fused["separate"] + 10.0 and chans["multi"] >= 45.0)
    print("%s: CT + PET vtkMultiVolume %.2f dB, plain vtkVolumes %.2f; 6 channels %.2f; %s"
          % ("ok" if ok else "FAILED", fused["multi"], fused["separate"], chans["multi"], out))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
