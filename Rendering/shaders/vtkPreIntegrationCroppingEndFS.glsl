// End of the cropping loop (vtkPreIntegrationCroppingLoopFS.glsl) in the slice and entry
// passes' main(): combines the piece's src into the slab's, front to back: "over" for
// composite and isosurface, the other blend modes' own operation otherwise (the larger encoded value for
// maximum and minimum, the sum for average and additive). Knows nothing of the
// classification.
#if !defined(BLEND_MODE) || BLEND_MODE == 5
    cropTotal += (1.0 - cropTotal.a) * src;
#elif BLEND_MODE <= 2 && defined(DEPENDENT)
    cropTotal = src.a > cropTotal.a ? src : cropTotal; // the front one on ties
#elif BLEND_MODE <= 2
    cropTotal = max(cropTotal, src);
#else
    cropTotal += src;
#endif
  }
  vec4 src = cropTotal;
