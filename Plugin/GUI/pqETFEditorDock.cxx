#include "pqETFEditorDock.h"

#include "vtkETFHistogramEditorItem.h"
#include "vtkETFJSONReader.h"
#include "vtkETFJSONWriter.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkGMMHistogramFilter.h"

#include "pqActiveObjects.h"
#include "pqApplicationCore.h"
#include "pqDataRepresentation.h"
#include "pqPipelineSource.h"
#include "pqServer.h"
#include "pqServerManagerModel.h"
#include "pqUndoStack.h"
#include "pqView.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMSourceProxy.h"
#include "vtkSMStringVectorProperty.h"
#include "vtkSmartPointer.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QPointer>
#include <QPushButton>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>

#include <string>

namespace
{
const char* const FilterXMLName = "GaussianMixtureHistogram";
const char* const SetPropertyName = "ETFSet";

// A vtkCallbackCommand that calls a member of the dock.
template <typename F>
vtkSmartPointer<vtkCallbackCommand> MakeCallback(F* function)
{
  auto command = vtkSmartPointer<vtkCallbackCommand>::New();
  command->SetClientData(function);
  command->SetCallback([](vtkObject*, unsigned long, void* clientData, void*) {
    (*static_cast<F*>(clientData))();
  });
  return command;
}
}

struct pqETFEditorDock::Internals
{
  vtkNew<vtkGenericOpenGLRenderWindow> RenderWindow;
  vtkNew<vtkContextView> View;
  vtkNew<vtkETFHistogramEditorItem> Editor;
  vtkNew<vtkEllipsoidalGaussianTransferFunction> Set;
  QVTKOpenGLNativeWidget* Widget = nullptr;
  QLabel* Status = nullptr;
  QPushButton* UseFitted = nullptr;

  QPointer<pqPipelineSource> Filter;
  QPointer<pqDataRepresentation> Representation;
  // The ETFSet text last written or read: a property change to the same
  // text is our own (or changes nothing).
  std::string PropertyText;
  bool Loading = false;

  std::function<void()> OnSetModified, OnInteractionEnd, OnPropertyModified;
  vtkSmartPointer<vtkCallbackCommand> SetCommand, EndCommand, PropertyCommand;
  unsigned long SetObserver = 0, EndObserver = 0, PropertyObserver = 0;
  vtkSmartPointer<vtkSMProperty> ObservedProperty;

  vtkSMProperty* SetProperty() const
  {
    return this->Representation ? this->Representation->getProxy()->GetProperty(SetPropertyName)
                                : nullptr;
  }
};

//------------------------------------------------------------------------------
pqETFEditorDock::pqETFEditorDock(QWidget* parent)
  : Superclass(parent)
  , Internal(new Internals)
{
  Internals& d = *this->Internal;
  this->setWindowTitle("ETF Editor");

  QWidget* body = new QWidget(this);
  QVBoxLayout* layout = new QVBoxLayout(body);
  layout->setContentsMargins(2, 2, 2, 2);
  d.Widget = new QVTKOpenGLNativeWidget(body);
  d.Widget->setObjectName("ETFEditorView");
  d.Widget->setFocusPolicy(Qt::StrongFocus);
  d.Widget->setMinimumSize(300, 240);
  d.Widget->setRenderWindow(d.RenderWindow.Get());
  d.View->SetRenderWindow(d.RenderWindow);
  d.View->SetInteractor(d.Widget->interactor());
  d.View->GetScene()->AddItem(d.Editor);
  d.Editor->SetTransferFunction(d.Set);
  d.Widget->installEventFilter(this);
  layout->addWidget(d.Widget, 1);

  QHBoxLayout* row = new QHBoxLayout();
  d.Status = new QLabel(body);
  d.Status->setObjectName("ETFEditorStatus");
  d.Status->setWordWrap(true);
  d.UseFitted = new QPushButton("Use fitted set", body);
  d.UseFitted->setObjectName("ETFEditorUseFitted");
  d.UseFitted->setToolTip("Copy the filter's fitted ETF set (TransferFunctionJSON) into ETFSet");
  row->addWidget(d.Status, 1);
  row->addWidget(d.UseFitted);
  layout->addLayout(row);
  this->setWidget(body);

  d.OnSetModified = [this]() { this->onSetModified(); };
  d.OnInteractionEnd = [this]() { this->onInteractionEnd(); };
  d.OnPropertyModified = [this]() { this->onPropertyModified(); };
  d.SetCommand = MakeCallback(&d.OnSetModified);
  d.EndCommand = MakeCallback(&d.OnInteractionEnd);
  d.PropertyCommand = MakeCallback(&d.OnPropertyModified);
  d.SetObserver = d.Set->AddObserver(vtkCommand::ModifiedEvent, d.SetCommand);
  d.EndObserver = d.Editor->AddObserver(vtkCommand::EndInteractionEvent, d.EndCommand);

  QObject::connect(d.UseFitted, &QPushButton::clicked, this, &pqETFEditorDock::useFittedSet);
  pqActiveObjects& active = pqActiveObjects::instance();
  QObject::connect(&active, SIGNAL(sourceChanged(pqPipelineSource*)), this, SLOT(updateTarget()));
  QObject::connect(&active, SIGNAL(viewChanged(pqView*)), this, SLOT(updateTarget()));
  QObject::connect(&active, SIGNAL(representationChanged(pqDataRepresentation*)), this,
    SLOT(updateTarget()));
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  // A Show() after the source became active adds a representation without
  // changing the active source.
  QObject::connect(model, SIGNAL(representationAdded(pqRepresentation*)), this,
    SLOT(updateTarget()), Qt::QueuedConnection);
  this->updateTarget();
}

//------------------------------------------------------------------------------
pqETFEditorDock::~pqETFEditorDock()
{
  Internals& d = *this->Internal;
  if (d.ObservedProperty)
  {
    d.ObservedProperty->RemoveObserver(d.PropertyObserver);
  }
  d.Set->RemoveObserver(d.SetObserver);
  d.Editor->RemoveObserver(d.EndObserver);
}

//------------------------------------------------------------------------------
bool pqETFEditorDock::eventFilter(QObject* watched, QEvent* event)
{
  // ParaView's Edit > Undo (Ctrl+Z), Delete and similar are window
  // shortcuts: without this they never reach the editor while it has focus.
  if (watched == this->Internal->Widget && event->type() == QEvent::ShortcutOverride)
  {
    QKeyEvent* key = static_cast<QKeyEvent*>(event);
    const bool control = key->modifiers() & Qt::ControlModifier;
    const bool undoKey = control && (key->key() == Qt::Key_Z || key->key() == Qt::Key_Y);
    const bool plainKey = !control && !(key->modifiers() & Qt::AltModifier);
    if (undoKey || plainKey)
    {
      event->accept();
      return true;
    }
  }
  return this->Superclass::eventFilter(watched, event);
}

//------------------------------------------------------------------------------
void pqETFEditorDock::updateTarget()
{
  Internals& d = *this->Internal;
  pqActiveObjects& active = pqActiveObjects::instance();
  pqPipelineSource* source = active.activeSource();
  pqView* view = active.activeView();
  pqPipelineSource* filter = nullptr;
  pqPipelineSource* data = nullptr;
  if (source && source->getProxy()->GetXMLName() == std::string(FilterXMLName))
  {
    filter = source;
    vtkSMProxy* input = vtkSMPropertyHelper(source->getProxy(), "Input").GetAsProxy(0);
    data = pqApplicationCore::instance()->getServerManagerModel()->findItem<pqPipelineSource*>(input);
  }
  else if (source)
  {
    data = source;
    for (pqPipelineSource* consumer : source->getAllConsumers())
    {
      if (consumer->getProxy()->GetXMLName() == std::string(FilterXMLName))
      {
        filter = consumer;
        break;
      }
    }
  }
  pqDataRepresentation* representation = (data && view) ? data->getRepresentation(view) : nullptr;
  if (representation && !representation->getProxy()->GetProperty(SetPropertyName))
  {
    representation = nullptr;
  }

  if (filter != d.Filter)
  {
    if (d.Filter)
    {
      QObject::disconnect(d.Filter, nullptr, this, nullptr);
    }
    d.Filter = filter;
    if (filter)
    {
      QObject::connect(filter, SIGNAL(dataUpdated(pqPipelineSource*)), this,
        SLOT(updateHistogram()));
    }
    this->updateHistogram();
  }
  if (representation != d.Representation)
  {
    if (d.ObservedProperty)
    {
      d.ObservedProperty->RemoveObserver(d.PropertyObserver);
      d.ObservedProperty = nullptr;
    }
    d.Representation = representation;
    if (vtkSMProperty* property = d.SetProperty())
    {
      d.ObservedProperty = property;
      d.PropertyObserver = property->AddObserver(vtkCommand::ModifiedEvent, d.PropertyCommand);
    }
    this->loadFromProperty(false);
  }

  QString status;
  const bool remote = active.activeServer() && active.activeServer()->isRemote();
  if (remote)
  {
    status = "Remote session: the panel reads the histogram in builtin sessions only.";
  }
  else if (!d.Filter)
  {
    status = "Select a Gaussian Mixture Histogram filter or its input.";
  }
  else if (!d.Representation)
  {
    status = "Show the filter's input in the active view.";
  }
  else if (d.Set->GetNumberOfFunctions() == 0)
  {
    status = "ETFSet is empty: press \"Use fitted set\".";
  }
  else
  {
    const char* type =
      vtkSMPropertyHelper(d.Representation->getProxy(), "Representation").GetAsString();
    status = QString("%1 ETFs on %2 (%3)")
               .arg(d.Set->GetNumberOfFunctions())
               .arg(data ? data->getSMName() : QString())
               .arg(type ? type : "");
  }
  d.Status->setText(status);
  d.UseFitted->setEnabled(d.Filter && d.Representation);
  d.Widget->setEnabled(d.Representation != nullptr);
}

//------------------------------------------------------------------------------
void pqETFEditorDock::updateHistogram()
{
  Internals& d = *this->Internal;
  vtkImageData* histogram = nullptr;
  vtkGMMHistogramFilter* mixture = nullptr;
  pqServer* server = d.Filter ? d.Filter->getServer() : nullptr;
  if (d.Filter && server && !server->isRemote())
  {
    // Builtin session: the client-side object is the pipeline's filter.
    vtkAlgorithm* algorithm =
      vtkAlgorithm::SafeDownCast(d.Filter->getProxy()->GetClientSideObject());
    mixture = vtkGMMHistogramFilter::SafeDownCast(algorithm);
    if (mixture)
    {
      histogram = vtkImageData::SafeDownCast(
        mixture->GetOutputDataObject(vtkGMMHistogramFilter::OUTPUT_HISTOGRAM));
    }
  }
  if (histogram && histogram->GetNumberOfPoints() == 0)
  {
    histogram = nullptr; // not executed yet
  }
  d.Editor->SetHistogram(histogram);
  d.Editor->SetMixtureFilter(mixture);
  d.RenderWindow->Render();
}

//------------------------------------------------------------------------------
void pqETFEditorDock::useFittedSet()
{
  Internals& d = *this->Internal;
  vtkSMProperty* property = d.SetProperty();
  if (!d.Filter || !property)
  {
    return;
  }
  vtkSMProxy* filter = d.Filter->getProxy();
  filter->UpdatePropertyInformation();
  const char* fitted = vtkSMPropertyHelper(filter, "TransferFunctionJSON").GetAsString();
  if (fitted && *fitted)
  {
    vtkSMPropertyHelper(d.Representation->getProxy(), SetPropertyName).Set(fitted);
    d.Representation->getProxy()->UpdateVTKObjects();
    d.Representation->renderViewEventually();
  }
}

//------------------------------------------------------------------------------
void pqETFEditorDock::onSetModified()
{
  // A drag writes the property once, at its release.
  if (!this->Internal->Loading && !this->Internal->Editor->IsInteracting())
  {
    this->pushToProperty();
  }
}

//------------------------------------------------------------------------------
void pqETFEditorDock::onInteractionEnd()
{
  this->pushToProperty();
}

//------------------------------------------------------------------------------
void pqETFEditorDock::pushToProperty()
{
  Internals& d = *this->Internal;
  if (!d.Representation || !d.SetProperty())
  {
    return;
  }
  const std::string text = vtkETFJSONWriter::ToString(d.Set);
  if (text.empty() || text == d.PropertyText)
  {
    return;
  }
  d.PropertyText = text;
  {
    // The editor's history is the undo of these edits (see the class comment).
    pqScopedUndoExclude keepOffParaViewUndo;
    vtkSMPropertyHelper(d.Representation->getProxy(), SetPropertyName).Set(text.c_str());
    d.Representation->getProxy()->UpdateVTKObjects();
  }
  d.Representation->renderViewEventually();
}

//------------------------------------------------------------------------------
void pqETFEditorDock::onPropertyModified()
{
  Internals& d = *this->Internal;
  vtkSMProperty* property = d.SetProperty();
  if (!property)
  {
    return;
  }
  const char* text = vtkSMPropertyHelper(property).GetAsString();
  if (text && d.PropertyText == text)
  {
    return; // our own write
  }
  this->loadFromProperty(true);
}

//------------------------------------------------------------------------------
void pqETFEditorDock::loadFromProperty(bool asUndoableEdit)
{
  Internals& d = *this->Internal;
  vtkSMProperty* property = d.SetProperty();
  const char* text = property ? vtkSMPropertyHelper(property).GetAsString() : nullptr;
  d.PropertyText = text ? text : "";
  d.Loading = true;
  if (d.PropertyText.empty())
  {
    vtkNew<vtkEllipsoidalGaussianTransferFunction> empty;
    d.Set->DeepCopy(empty);
  }
  else
  {
    vtkNew<vtkETFJSONReader> reader;
    reader->SetInputString(d.PropertyText);
    reader->ReadFromInputStringOn();
    if (asUndoableEdit)
    {
      reader->ReadInto(d.Set); // one step of the panel's undo history
    }
    else
    {
      // A new representation: its set, with a fresh history.
      reader->Update();
      d.Set->DeepCopy(reader->GetOutput());
    }
  }
  d.Loading = false;
  d.Editor->SetSelectedFunction(-1);
  d.RenderWindow->Render();
}
