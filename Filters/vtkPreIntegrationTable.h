// Public API of vtkPreIntegrationTable, the filter that computes the pre-integration table.
// The table math knows no OpenGL: the mapper in Rendering/ uploads this output as a texture.
/**
 * @class   vtkPreIntegrationTable
 * @brief   Computes the 2D pre-integration lookup table of a vtkVolumeProperty.
 *
 * The table holds, for every pair (front scalar sf, back scalar sb), the premultiplied
 * colour and opacity of a slab of length SampleDistance in which the scalar varies
 * linearly from sf to sb, under the emission-absorption model with VTK's transfer
 * functions (component 0 of the property), evaluated by VTK itself:
 *
 *   tau(s)       = -ln(1 - alpha_u(s)) / ScalarOpacityUnitDistance
 *   alpha(sf,sb) = 1 - exp(-d * int_0^1 tau(s(w)) dw)
 *   C(sf,sb)     = d * int_0^1 c(s(w)) tau(s(w)) exp(-d * int_0^w tau(s(w')) dw') dw
 *
 * with s(w) = sf + w (sb - sf). The diagonal (sf = sb) equals VTK's opacity-corrected
 * opacity 1 - (1 - alpha_u)^(d/u). alpha is symmetric in (sf, sb), C is not: the front
 * of the slab hides its back.
 *
 * The transfer functions are sampled 16 times per table bin and at every one of their
 * nodes (so a spike narrower than a bin still contributes its exact integral), and
 * integrated piece by piece; alpha_u is clamped to 1 - TransparencyFloor (default
 * 1e-30: an opacity of 1 is an extinction of 69 / ScalarOpacityUnitDistance).
 *
 * Output: vtkImageData of N x N x 1 points, origin (lo, lo, 0), spacing (D, D, 1) with
 * D = (hi - lo) / (N - 1), and a 4-component float point-data array "PreIntegration"
 * (active scalars; premultiplied RGBA). The x index is the front scalar, the y index the
 * back scalar. Field data: "SampleDistance", "ScalarRange", "ScalarOpacityUnitDistance",
 * "Method".
 *
 * Front-weighted table (ComputeFrontWeighted, off by default), for interpolated
 * pre-integrated lighting (Lum, Wilson & Ma 2004): lighting evaluated at the front and the
 * back of the slab and interpolated linearly, with weight 1 - w at the front:
 *
 *   A_f(sf,sb) = d * int_0^1 (1 - w) tau(s(w)) T(w) dw
 *   C_f(sf,sb) = d * int_0^1 (1 - w) c(s(w)) tau(s(w)) T(w) dw
 *
 * with T(w) = exp(-d * int_0^w tau). The back shares are C - C_f and alpha - A_f, so a
 * slab lit by (M_f, S_f) at its front and (M_b, S_b) at its back emits
 * M_f C_f + M_b (C - C_f) + S_f A_f + S_b (alpha - A_f). When on, the output has a second
 * 4-component float point-data array "PreIntegrationFront" (GetFrontWeightedArrayName();
 * C_f RGB, A_f; not the active scalars) on the same grid; the first array is unchanged.
 *
 * Input port 0 is optional: when a vtkImageData is connected and UseInputScalarRange is
 * on, the range of its active point scalars (component 0) is the table's scalar range.
 * A constant input (lo == hi) is not an error: the table then covers
 * [v - w, v + w] with w = max(0.5, 1e-3 |v|), and the output's origin, spacing and
 * "ScalarRange" field say so. An explicit ScalarRange with lo >= hi is an error.
 *
 * Bad input (no property, a transfer function without points, N outside [2, 8192],
 * d or u not finite and > 0, an invalid or non-finite range, an input without point
 * scalars or whose scalars have no finite range) is reported with vtkErrorMacro and
 * yields an empty output.
 *
 * The computation runs in parallel (vtkSMPTools) and reports progress; an abort
 * (SetAbortExecute) leaves the output empty.
 */
#ifndef vtkPreIntegrationTable_h
#define vtkPreIntegrationTable_h

#include "vtkImageAlgorithm.h"
#include "vtkPreIntegrationModule.h" // For export macro
#include "vtkSmartPointer.h"          // For the reused arrays

class vtkFloatArray;

class vtkImageData;
class vtkVolumeProperty;

class VTKPREINTEGRATION_EXPORT vtkPreIntegrationTable : public vtkImageAlgorithm
{
public:
  /// Creates a filter with the defaults below (automatic size, Exact, d = 1, [0, 255]).
  static vtkPreIntegrationTable* New();
  /// VTK's type information (GetClassName, IsA, SafeDownCast, ...).
  vtkTypeMacro(vtkPreIntegrationTable, vtkImageAlgorithm);
  /// Prints the settings.
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The integration methods (see SetMethod()).
  enum MethodType
  {
    /// O(N^2) sliding window over per-bin sub-slabs whose colour is integrated against
    /// their own attenuation; agrees with BruteForce to ~1e-6.
    Exact = 0,
    /// O(N^2) Engel et al.: T = int tau, K = int c tau; alpha exact, colour alpha dK/dT
    /// (the slab's mean colour, ignoring the attenuation inside the slab).
    IntegralFunctions = 1,
    /// O(N^3 x 16): every entry composites all its sampled pieces; for validation.
    BruteForce = 2
  };

  ///@{
  /**
   * The property whose component-0 colour (RGB, or gray expanded to RGB) and scalar
   * opacity transfer functions and ScalarOpacityUnitDistance define the table.
   */
  /// Sets the property (reference counted; nullptr unsets it).
  virtual void SetVolumeProperty(vtkVolumeProperty* property);
  /// Returns the property, nullptr if none is set.
  vtkGetObjectMacro(VolumeProperty, vtkVolumeProperty);
  ///@}

  ///@{
  /**
   * Slab length d in world units; must be finite and > 0 (checked when executing).
   * Default 1.
   */
  /// Sets the slab length d.
  vtkSetMacro(SampleDistance, double);
  /// Returns the slab length d.
  vtkGetMacro(SampleDistance, double);
  ///@}

  ///@{
  /**
   * Number of table entries N along each axis, in [2, 8192] (checked when executing), or
   * 0 (the default) for automatic: see GetEffectiveTableSize().
   */
  /// Sets N, or 0 for automatic.
  vtkSetMacro(TableSize, int);
  /// Returns the N that was set (0: automatic), not the effective one.
  vtkGetMacro(TableSize, int);
  ///@}

  ///@{
  /**
   * Scalar range [lo, hi] covered by the table when no input is connected or
   * UseInputScalarRange is off. Default [0, 255].
   */
  /// Sets the explicit range [lo, hi].
  vtkSetVector2Macro(ScalarRange, double);
  /// Returns the explicit range, not the one the last execution used (see the output's
  /// "ScalarRange" field).
  vtkGetVector2Macro(ScalarRange, double);
  ///@}

  ///@{
  /**
   * Use the range of the input's active scalars (component 0) when an input is
   * connected. Default on.
   */
  /// Sets whether the input's range is used.
  vtkSetMacro(UseInputScalarRange, vtkTypeBool);
  /// Returns whether the input's range is used.
  vtkGetMacro(UseInputScalarRange, vtkTypeBool);
  /// UseInputScalarRangeOn() / UseInputScalarRangeOff().
  vtkBooleanMacro(UseInputScalarRange, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Integration method. Default Exact.
   */
  /// Sets the method, clamped to [Exact, BruteForce].
  vtkSetClampMacro(Method, int, Exact, BruteForce);
  /// Returns the method.
  vtkGetMacro(Method, int);
  /// SetMethod(Exact).
  void SetMethodToExact() { this->SetMethod(Exact); }
  /// SetMethod(IntegralFunctions).
  void SetMethodToIntegralFunctions() { this->SetMethod(IntegralFunctions); }
  /// SetMethod(BruteForce).
  void SetMethodToBruteForce() { this->SetMethod(BruteForce); }
  /// The method's name ("Exact", ...), as in the output's "Method" field.
  const char* GetMethodAsString();
  /// The name of a method value; "Unknown" for any other value.
  static const char* GetMethodAsString(int method);
  ///@}

  ///@{
  /**
   * Also compute the front-weighted table (C_f, A_f) as the point-data array
   * "PreIntegrationFront" (see the class comment). Exact and BruteForce integrate it
   * exactly (as the table); IntegralFunctions gives its analogue without attenuation
   * inside the slab, A_f = alpha int (1 - w) tau / int tau (and C_f likewise), as
   * approximate as its colour. Costs about 3.5x Exact's CPU time (docs/table.md).
   * Default off.
   */
  /// Sets whether the front-weighted table is computed.
  vtkSetMacro(ComputeFrontWeighted, vtkTypeBool);
  /// Returns whether the front-weighted table is computed.
  vtkGetMacro(ComputeFrontWeighted, vtkTypeBool);
  /// ComputeFrontWeightedOn() / ComputeFrontWeightedOff().
  vtkBooleanMacro(ComputeFrontWeighted, vtkTypeBool);
  /// The name of the front-weighted table's point-data array: "PreIntegrationFront".
  static const char* GetFrontWeightedArrayName() { return "PreIntegrationFront"; }

  ///@}

  ///@{
  /**
   * The clamp of the opacity: alpha_u is taken as at most 1 - TransparencyFloor, so
   * tau <= -ln(TransparencyFloor) / u and a slab of length d transmits at least
   * TransparencyFloor^(d / u). Default 1e-30 (tau <= 69 / u: an opacity of 1 is opaque
   * within 0.17 u to 1e-5); clamped to [1e-30, 1e-2]. vtkPreIntegratedVolumeMapper sets
   * 1e-7 (tau <= 16.1 / u, the float64 reference's clamp) where a gradient opacity scales
   * the extinction of its pre-integrated slabs.
   */
  vtkSetClampMacro(TransparencyFloor, double, 1e-30, 1e-2);
  vtkGetMacro(TransparencyFloor, double);
  ///@}

  /**
   * The table size used for execution: TableSize when set (non-zero), otherwise 256
   * without input and 512 with one, whatever its type. 8-bit data too: interpolated
   * scalars fall between the grey values, and a table of one entry per value, looked up
   * bilinearly, capped the mapper at ~46 dB on 8-bit CT with narrow spikes (512: 54-59
   * dB). Not larger: the mapper's frame time grows with the table (texture cache: +3 %
   * at 512 and +16 % at 1024 over 256 on the benchmark scenes). The transfer function is
   * integrated at 16 samples per bin and at its nodes, so nothing narrower than a bin is
   * lost, only smeared over one bin. The input's type is known after UpdateInformation().
   */
  int GetEffectiveTableSize();

  /**
   * Includes the modification time of the volume property and its transfer functions.
   */
  vtkMTimeType GetMTime() override;

protected:
  vtkPreIntegrationTable();
  ~vtkPreIntegrationTable() override;

  static constexpr int MinimumTableSize = 2;
  static constexpr int MaximumTableSize = 8192;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestUpdateExtent(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  vtkVolumeProperty* VolumeProperty = nullptr;
  double SampleDistance = 1.0;
  int TableSize = 0;
  double ScalarRange[2] = { 0.0, 255.0 };
  vtkTypeBool UseInputScalarRange = 1;
  int Method = Exact;
  vtkTypeBool ComputeFrontWeighted = 0;
  double TransparencyFloor = 1e-30;

private:
  vtkPreIntegrationTable(const vtkPreIntegrationTable&) = delete;
  void operator=(const vtkPreIntegrationTable&) = delete;

  // The table's range from the input or ScalarRange; false (after an error) if invalid.
  bool ComputeScalarRange(vtkImageData* input, double range[2]);

  // An n x n RGBA float array named name: the last one made in that slot when nothing
  // else holds it any more (a changed transfer function's table then reuses its memory:
  // a new 16 n^2 bytes cost llvmpipe's process the kernel's zeroing of the pages), else
  // a new one; nullptr if it cannot be allocated.
  vtkFloatArray* TableArray(int slot, int n, const char* name);

  int InputScalarType = -1; // from the pipeline information, -1 without input
  vtkSmartPointer<vtkFloatArray> Arrays[2]; // the last table and front-weighted table
};

#endif
