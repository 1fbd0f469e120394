// The table of a two-spike transfer function shown as an image: premultiplied RGB composited
// over black, x = front scalar, y = back scalar, one screen pixel per entry.
// Besides the regression image (loose in VTK 9.1), the rendered pixels must be exactly the
// table's 8-bit values, and the picture must show what the model says: black where both
// ends lie in the same empty interval, colour wherever a slab crosses a spike, and the two
// halves differ (front hides back).
#include "PreIntegrationTestUtilities.h"

#include "vtkCamera.h"
#include "vtkImageActor.h"
#include "vtkImageChangeInformation.h"
#include "vtkImageExtractComponents.h"
#include "vtkImageMapper3D.h"
#include "vtkImageShiftScale.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

int TestPreIntegrationTableImage(int argc, char* argv[])
{
  const int n = 256;
  vtkNew<vtkPiecewiseFunction> opacity;
  const double a[][2] = { { 0, 0 }, { 70, 0 }, { 80, 0.6 }, { 90, 0 }, { 170, 0 }, { 180, 0.9 },
    { 190, 0 }, { 255, 0 } };
  for (const auto& p : a)
  {
    opacity->AddPoint(p[0], p[1]);
  }
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0, 0.2, 0.2, 0.2);
  color->AddRGBPoint(80, 1.0, 0.5, 0.2);
  color->AddRGBPoint(180, 0.9, 0.9, 1.0);
  color->AddRGBPoint(255, 1.0, 1.0, 1.0);
  vtkNew<vtkVolumeProperty> property;
  property->SetScalarOpacity(opacity);
  property->SetColor(color);

  vtkNew<vtkPreIntegrationTable> table;
  table->SetVolumeProperty(property);
  table->SetScalarRange(0, 255);
  table->SetSampleDistance(4.0);
  vtkNew<vtkImageExtractComponents> rgb;
  rgb->SetInputConnection(table->GetOutputPort());
  rgb->SetComponents(0, 1, 2);
  vtkNew<vtkImageShiftScale> to8;
  to8->SetInputConnection(rgb->GetOutputPort());
  to8->SetScale(255.0);
  to8->SetOutputScalarTypeToUnsignedChar();
  to8->ClampOverflowOn();
  vtkNew<vtkImageChangeInformation> pixels; // one world unit per entry
  pixels->SetInputConnection(to8->GetOutputPort());
  pixels->SetOutputOrigin(0, 0, 0);
  pixels->SetOutputSpacing(1, 1, 1);
  pixels->Update();
  vtkImageData* image = pixels->GetOutput();

  vtkNew<vtkImageActor> actor;
  actor->GetMapper()->SetInputConnection(pixels->GetOutputPort());
  actor->InterpolateOff();
  actor->GetMapper()->BorderOn(); // pixels as squares around their points: 1:1 on screen
  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(0.5, 0.0, 0.5);
  vtkNew<vtkRenderWindow> window;
  window->SetSize(n, n);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(0.5 * (n - 1), 0.5 * (n - 1), 0);
  camera->SetPosition(0.5 * (n - 1), 0.5 * (n - 1), 1000);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(0.5 * n);
  renderer->ResetCameraClippingRange();
  window->Render();

  int failures = 0;
  // The screen shows the table, pixel for pixel.
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->Update();
  auto* screen = vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
  auto* values = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  int worst = 0;
  const int sc = screen->GetNumberOfComponents();
  for (vtkIdType i = 0; i < static_cast<vtkIdType>(n) * n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      worst = std::max(worst, std::abs(int(screen->GetValue(sc * i + c)) - int(values->GetValue(3 * i + c))));
    }
  }
  std::cout << "screen vs table: max difference " << worst << " levels\n";
  if (worst > 1)
  {
    std::cerr << "FAILED: the rendered image is not the table (max difference " << worst << ")\n";
    ++failures;
  }
  // What the picture must show.
  auto pixel = [&](int x, int y, int c) { return int(values->GetValue(3 * (y * n + x) + c)); };
  const int blackSquares[][2] = { { 10, 60 }, { 100, 160 }, { 200, 250 } };
  for (const auto& s : blackSquares)
  {
    for (int y = s[0]; y <= s[1]; ++y)
    {
      for (int x = s[0]; x <= s[1]; ++x)
      {
        if (pixel(x, y, 0) + pixel(x, y, 1) + pixel(x, y, 2) != 0)
        {
          std::cerr << "FAILED: (" << x << ", " << y << ") in an empty interval is not black\n";
          ++failures;
          y = s[1] + 1;
          break;
        }
      }
    }
  }
  std::cout << "red at (40, 120), (120, 40): " << pixel(40, 120, 0) << ", " << pixel(120, 40, 0)
            << "; blue at (120, 230), (230, 120): " << pixel(120, 230, 2) << ", "
            << pixel(230, 120, 2) << "\n";
  if (pixel(40, 120, 0) < 50 || pixel(120, 40, 0) < 50 || pixel(120, 230, 2) < 50 ||
    pixel(230, 120, 2) < 50)
  {
    std::cerr << "FAILED: slabs crossing a spike are not bright\n";
    ++failures;
  }
  // Crossing both spikes: from below, the orange spike is in front, from above, the white one.
  const int up = pixel(40, 230, 0) - pixel(40, 230, 2);   // sf = 40, sb = 230
  const int down = pixel(230, 40, 0) - pixel(230, 40, 2); // sf = 230, sb = 40
  std::cout << "red - blue crossing both spikes: upwards " << up << ", downwards " << down << "\n";
  if (!(up > down))
  {
    std::cerr << "FAILED: the front spike does not dominate the colour\n";
    ++failures;
  }

  const int retVal = vtkRegressionTestImage(window);
  if (retVal == vtkRegressionTester::FAILED)
  {
    ++failures;
  }
  return failures ? 1 : 0;
}
