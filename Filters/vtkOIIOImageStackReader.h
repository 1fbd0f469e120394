// Public API of vtkOIIOImageStackReader, the image-stack volume reader. No OpenImageIO type
// appears here (the private vtkOIIOImageStack* helpers hold them); the reader knows no
// rendering.
/**
 * @class   vtkOIIOImageStackReader
 * @brief   Reads a volume from a stack of 2D images with OpenImageIO.
 *
 * Each 2D image is one slice (z = k for the k-th slice). The slices come from, in this
 * order of precedence (the first that is set wins; a warning names the ignored ones):
 *
 * 1. SetFileNames(): an explicit, ordered list of files (an empty list is an error);
 * 2. SetFilePattern() + SetFileRange(): a printf-style pattern with exactly one integer
 *    conversion, e.g. "slice_%04d.png", expanded for every number in [first, last];
 * 3. SetFileName(): a directory (its image files, by the extensions OpenImageIO knows,
 *    in natural order: slice2 < slice10) or one file whose subimages (pages of a
 *    multi-page TIFF, parts of a multi-part EXR, ...) are the slices.
 *
 * Every format OpenImageIO reads works (PNG, TIFF, JPEG, OpenEXR, ...). The output is a
 * vtkImageData (no input port) whose point scalars, named "ImageFile", keep the file's
 * pixel type: 8/16/32/64-bit signed or unsigned integers, float and double; half floats
 * become float. All slices must have the size, channel count and
 * pixel type of the first one, otherwise reading fails with an error naming the slice.
 *
 * Colour: SetComponent() chooses what a multi-channel file gives. Luminance (-1, the
 * default) gives one component: channel 0 of 1- or 2-channel (grey+alpha) files,
 * and Rec. 709 luma 0.2126 R + 0.7152 G + 0.0722 B of channels 0-2 for 3 or more
 * channels, computed on the stored values (no colour-space conversion; rounded for
 * integer types; alpha ignored). k >= 0 gives channel k alone. AllChannels (-2) keeps
 * every channel as a component. Alpha is never premultiplied into colour.
 *
 * Orientation: image files store their top row first, VTK images start at the bottom
 * (y = 0). With FileLowerLeft off (the default) the reader flips rows so that the image
 * appears upright in VTK: file row 0 goes to y = height - 1. With FileLowerLeft on, file
 * row r goes to y = r. Orientation metadata (EXIF/TIFF "Orientation") is ignored.
 *
 * Spacing and origin: the output origin is DataOrigin. The z spacing is always
 * DataSpacing[2] (2D files do not record the slice distance). The x/y spacing is
 * DataSpacing[0], DataSpacing[1], unless UseFileSpacing is on (the default) and the first
 * slice records a physical resolution (XResolution/YResolution with ResolutionUnit inch
 * or cm, as TIFF, PNG pHYs and JPEG JFIF can): then x = 1/XResolution and
 * y = 1/YResolution, in millimetres. So with UseFileSpacing on, file metadata wins over
 * DataSpacing for x and y; turn it off to impose DataSpacing.
 *
 * Pipeline: RequestInformation opens only the first slice's header (and, for a
 * multi-image file, every subimage's header), never pixels. RequestData reads only the
 * slices (and rows) of the requested update extent, one progress event per slice, and
 * checks each slice's header as it goes, so a missing or mismatching slice outside the
 * requested extent goes unnoticed until it is requested.
 *
 * Errors (missing or unreadable file, mismatching slice, empty list, a pattern or a
 * directory that yields no file, bad pattern, channel out of range) are reported with
 * vtkErrorMacro naming the file and the reason; the output is then an empty image and
 * GetErrorCode() is a vtkErrorCode (FileNotFoundError, UnrecognizedFileTypeError,
 * FileFormatError, NoFileNameError, UserError, ...); it is NoError after a good read.
 * A failure found by RequestInformation (no slices, first file unreadable, ...) leaves an
 * empty whole extent and lets the request succeed: downstream filters see an empty image.
 * A failure while reading pixels (a later slice missing, mismatching or corrupt) also
 * fails the request, so downstream filters do not run on missing data; the executive
 * then reports the failed request as well.
 */

#ifndef vtkOIIOImageStackReader_h
#define vtkOIIOImageStackReader_h

#include "vtkImageAlgorithm.h"
#include "vtkPreIntegrationModule.h" // for export macro

#include <memory> // for std::unique_ptr
#include <string> // for std::string

class vtkImageData;
class vtkStringArray;

class VTKPREINTEGRATION_EXPORT vtkOIIOImageStackReader : public vtkImageAlgorithm
{
public:
  /// Creates a reader with no input set and the defaults below.
  static vtkOIIOImageStackReader* New();
  /// VTK's type information (GetClassName, IsA, SafeDownCast, ...).
  vtkTypeMacro(vtkOIIOImageStackReader, vtkImageAlgorithm);
  /// Prints the settings and what the last RequestInformation found.
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Values of Component other than a channel index.
  enum ComponentModes
  {
    AllChannels = -2,
    Luminance = -1
  };

  /// How the slices were found by the last RequestInformation (see GetInputMode()).
  enum InputModes
  {
    NoInput = 0,
    FileNamesInput,
    FilePatternInput,
    DirectoryInput,
    MultiImageFileInput
  };

  ///@{
  /**
   * A directory of slices or a single (multi-subimage) image file. Lowest precedence.
   */
  /// Sets the directory or file (copied; nullptr or "" unsets it).
  vtkSetFilePathMacro(FileName);
  /// Returns the directory or file, nullptr if none is set.
  vtkGetFilePathMacro(FileName);
  ///@}

  ///@{
  /**
   * An explicit, ordered list of slice files. Highest precedence; nullptr unsets it.
   * Changing the array's contents later also re-executes the reader.
   */
  /// Sets the list (reference counted, not copied).
  virtual void SetFileNames(vtkStringArray* names);
  /// Returns the list, nullptr if none is set.
  vtkGetObjectMacro(FileNames, vtkStringArray);
  ///@}

  ///@{
  /**
   * A printf-style pattern with exactly one integer conversion (%d, %i or %u with optional
   * flags '0', '-', '+', ' ' and a width, e.g. "/data/slice_%04d.tif"; "%%" is a literal
   * '%'), expanded for FileRange[0] to FileRange[1] (inclusive, first <= last). Used
   * when no FileNames are set.
   */
  /// Sets the pattern (copied; nullptr or "" unsets it). Checked when executing.
  vtkSetStringMacro(FilePattern);
  /// Returns the pattern, nullptr if none is set.
  vtkGetStringMacro(FilePattern);
  /// Sets the numbers [first, last] the pattern is expanded for (default 0, 0).
  vtkSetVector2Macro(FileRange, int);
  /// Returns the numbers [first, last].
  vtkGetVector2Macro(FileRange, int);
  ///@}

  ///@{
  /**
   * What a multi-channel file gives: Luminance (-1, default), AllChannels (-2), or the
   * index of one channel (an index beyond the file's channels is an error).
   */
  /// Sets the component mode or channel, clamped to >= AllChannels.
  vtkSetClampMacro(Component, int, AllChannels, VTK_INT_MAX);
  /// Returns the component mode or channel.
  vtkGetMacro(Component, int);
  /// SetComponent(Luminance).
  void SetComponentToLuminance() { this->SetComponent(Luminance); }
  /// SetComponent(AllChannels).
  void SetComponentToAllChannels() { this->SetComponent(AllChannels); }
  ///@}

  ///@{
  /**
   * Off (default): file row 0 (the top of the picture) becomes y = height - 1, so the
   * picture is upright in VTK. On: file row r becomes y = r.
   */
  /// Sets whether file rows are kept in order (no flip).
  vtkSetMacro(FileLowerLeft, vtkTypeBool);
  /// Returns whether file rows are kept in order.
  vtkGetMacro(FileLowerLeft, vtkTypeBool);
  /// FileLowerLeftOn() / FileLowerLeftOff().
  vtkBooleanMacro(FileLowerLeft, vtkTypeBool);
  ///@}

  ///@{
  /**
   * Spacing (default 1, 1, 1) and origin (default 0, 0, 0) of the output. DataSpacing[2]
   * is always the slice spacing; see UseFileSpacing for x and y.
   */
  /// Sets the spacing (x, y unless taken from the file; z always).
  vtkSetVector3Macro(DataSpacing, double);
  /// Returns the spacing that was set, not the one the output got from the file.
  vtkGetVector3Macro(DataSpacing, double);
  /// Sets the output origin.
  vtkSetVector3Macro(DataOrigin, double);
  /// Returns the output origin.
  vtkGetVector3Macro(DataOrigin, double);
  ///@}

  ///@{
  /**
   * On (default): x/y spacing from the first slice's physical resolution when it has one
   * (in mm), overriding DataSpacing[0..1]. Off: always DataSpacing.
   */
  /// Sets whether the file's resolution gives the x/y spacing.
  vtkSetMacro(UseFileSpacing, vtkTypeBool);
  /// Returns whether the file's resolution gives the x/y spacing.
  vtkGetMacro(UseFileSpacing, vtkTypeBool);
  /// UseFileSpacingOn() / UseFileSpacingOff().
  vtkBooleanMacro(UseFileSpacing, vtkTypeBool);
  ///@}

  ///@{
  /**
   * What the last RequestInformation (e.g. UpdateInformation()) found: the input mode,
   * the number of slices, the channels of the files, OpenImageIO's format name of the
   * first slice ("tiff", "png", ...), whether x/y spacing came from the file, and the
   * name of slice k (for a multi-image file, "file[subimage k]"). Zero/empty after an
   * error.
   */
  /// One of InputModes. Kept after an error, except NoInput for a FileName that does not
  /// exist.
  int GetInputMode() const;
  /// The input mode's name: "FileNames", "FilePattern", "Directory", "MultiImageFile", "None".
  const char* GetInputModeAsString() const;
  /// The number of slices.
  int GetNumberOfSlices() const;
  /// The channels of the files (before Component chooses from them).
  int GetNumberOfFileChannels() const;
  /// OpenImageIO's format name of the first slice.
  const char* GetFileFormatName() const;
  /// Whether the x/y spacing came from the first slice's resolution.
  bool GetSpacingFromFile() const;
  /// The name of slice k; empty when k is out of range.
  std::string GetSliceName(int k) const;
  ///@}

  /**
   * Natural order of strings: runs of digits compare by value ("slice2" < "slice10"),
   * the rest case-insensitively; ties are broken by plain byte order. Returns <0, 0, >0.
   */
  static int NaturalCompare(const char* a, const char* b);

  /**
   * Includes the FileNames array's modification time.
   */
  vtkMTimeType GetMTime() override;

protected:
  vtkOIIOImageStackReader();
  ~vtkOIIOImageStackReader() override;

  int RequestInformation(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  char* FileName = nullptr;
  vtkStringArray* FileNames = nullptr;
  char* FilePattern = nullptr;
  int FileRange[2] = { 0, 0 };
  int Component = Luminance;
  vtkTypeBool FileLowerLeft = false;
  double DataSpacing[3] = { 1.0, 1.0, 1.0 };
  double DataOrigin[3] = { 0.0, 0.0, 0.0 };
  vtkTypeBool UseFileSpacing = true;

private:
  vtkOIIOImageStackReader(const vtkOIIOImageStackReader&) = delete;
  void operator=(const vtkOIIOImageStackReader&) = delete;

  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;

  bool BuildSliceList();
  bool ReadFirstHeader();
  bool ReadSlices(vtkImageData* output, const int extent[6]);
};

#endif
