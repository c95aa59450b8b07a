// etf-explore: the main job. Reads a volume, builds the (value, gradient
// magnitude) histogram, fits the mixture by greedy EM, prints the components
// and writes <prefix>-histogram.png (the histogram with each ETF's one- and
// two-sigma ellipses in its colour) and <prefix>-etf.json (the ETF set).
#include "etfHistogramPlot.h"

#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkGMMHistogramFilter.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkNrrdReader.h"
#include "vtkPNGWriter.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <string>

namespace
{
struct Options
{
  std::string Input;
  std::string OutputPrefix = "etf";
  int MaximumComponents = 6;
  int FixedComponents = 0; // 0: the data chooses k
  int Seed = 1;
  int PlotSize = 512;
};

void PrintUsage()
{
  std::cerr << "usage: etf-explore VOLUME.nhdr [--output PREFIX] [--max-components K]\n"
               "                   [--components K] [--seed S] [--plot-size PIXELS]\n";
}

bool ParseOptions(int argc, char* argv[], Options& options)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    const bool hasValue = i + 1 < argc;
    if (arg == "--output" && hasValue)
      options.OutputPrefix = argv[++i];
    else if (arg == "--max-components" && hasValue)
      options.MaximumComponents = std::atoi(argv[++i]);
    else if (arg == "--components" && hasValue)
      options.FixedComponents = std::atoi(argv[++i]);
    else if (arg == "--seed" && hasValue)
      options.Seed = std::atoi(argv[++i]);
    else if (arg == "--plot-size" && hasValue)
      options.PlotSize = std::atoi(argv[++i]);
    else if (!arg.empty() && arg[0] != '-' && options.Input.empty())
      options.Input = arg;
    else
      return false;
  }
  return !options.Input.empty() && options.MaximumComponents > 0 && options.PlotSize > 15;
}

void PrintComponents(vtkTable* table)
{
  std::cout << "component      weight       mean0       mean1       cov00       cov01       cov11\n";
  for (vtkIdType row = 0; row < table->GetNumberOfRows(); ++row)
  {
    std::cout << std::setw(9) << row;
    for (const char* column : { "Weight", "Mean0", "Mean1", "Cov00", "Cov01", "Cov11" })
    {
      std::cout << std::setw(12) << std::setprecision(5)
                << table->GetValueByName(row, column).ToDouble();
    }
    std::cout << "\n";
  }
}
} // namespace

int main(int argc, char* argv[])
{
  Options options;
  if (!ParseOptions(argc, argv, options))
  {
    PrintUsage();
    return 2;
  }

  vtkNew<vtkNrrdReader> reader;
  reader->SetFileName(options.Input.c_str());

  vtkNew<vtkGMMHistogramFilter> fitter;
  fitter->SetInputConnection(reader->GetOutputPort());
  fitter->SetSeed(options.Seed);
  if (options.FixedComponents > 0)
  {
    fitter->SetComponentCountCriterionToFixed();
    fitter->SetMaximumNumberOfComponents(options.FixedComponents);
  }
  else
  {
    fitter->SetMaximumNumberOfComponents(options.MaximumComponents);
  }
  fitter->Update();

  vtkTable* components = vtkTable::SafeDownCast(fitter->GetOutputDataObject(1));
  vtkEllipsoidalGaussianTransferFunction* functions = fitter->GetTransferFunction();
  if (!components || components->GetNumberOfRows() == 0)
  {
    std::cerr << "etf-explore: no mixture could be fitted to " << options.Input << "\n";
    return 1;
  }
  std::cout << options.Input << ": " << components->GetNumberOfRows()
            << " components (value, gradient magnitude in world units)\n";
  PrintComponents(components);

  auto plot = PlotHistogramWithEllipses(fitter->GetOutput(0), functions, options.PlotSize);
  const std::string plotName = options.OutputPrefix + "-histogram.png";
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(plotName.c_str());
  writer->SetInputData(plot);
  writer->Write();
  const std::string jsonName = options.OutputPrefix + "-etf.json";
  if (!functions->Save(jsonName.c_str()))
  {
    return 1;
  }
  std::cout << "wrote " << plotName << " and " << jsonName << "\n";
  return 0;
}
