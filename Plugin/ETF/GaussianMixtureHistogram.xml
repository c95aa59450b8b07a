<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="GaussianMixtureHistogram"
                 class="vtkPVGMMHistogramFilter"
                 label="Gaussian Mixture Histogram">
      <Documentation
        long_help="2D feature histogram of a volume (value and gradient magnitude) and its greedy-EM Gaussian mixture: the ellipsoidal Gaussian transfer functions."
        short_help="Feature histogram and Gaussian mixture of a volume.">
        Computes the 2D histogram of a volume's feature space (a point array's
        value against its gradient magnitude) and fits a Gaussian mixture to it
        by greedy EM. Output 0 is the histogram (an image, viewable in an image
        or render view), output 1 the component table (one row per Gaussian;
        spreadsheet view). The fitted ETF set, as JSON text, is the information
        property TransferFunctionJSON, which the "Ellipsoidal Gaussian Volume"
        representation takes as its ETF Set. Under MPI the histogram is that of
        the whole volume (ghost-aware, exact) and every rank fits the same
        mixture; outputs are on rank 0.
      </Documentation>

      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point"/>
        <Documentation>A volume (image data with a point array).</Documentation>
      </InputProperty>

      <StringVectorProperty name="SelectInputScalars"
                            label="Scalars"
                            command="SetInputArrayToProcess"
                            number_of_elements="5"
                            element_types="0 0 0 0 2"
                            animateable="0">
        <ArrayListDomain name="array_list" attribute_type="Scalars" input_domain_name="input_array">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The point array whose value and gradient magnitude are histogrammed.</Documentation>
      </StringVectorProperty>

      <IntVectorProperty name="ValueComponent" label="Value Component"
                         command="SetValueComponent" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>The component of the array (for multi-component arrays).</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="NumberOfBins" label="Number Of Bins"
                         command="SetNumberOfBins" number_of_elements="2" default_values="256 256">
        <IntRangeDomain name="range" min="2 2" max="2048 2048"/>
        <Documentation>Bins along the value and the gradient-magnitude axes.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="UseCustomRange0" label="Custom Value Range"
                         command="SetUseCustomRange0" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Bin the values over Value Range instead of the data range.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CustomRange0" label="Value Range"
                            command="SetCustomRange0" number_of_elements="2" default_values="0 1">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseCustomRange0" value="1"/>
        </Hints>
        <Documentation>The value axis range (minimum &lt; maximum).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseCustomRange1" label="Custom Gradient Range"
                         command="SetUseCustomRange1" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Bin the gradient magnitudes over Gradient Range instead of the data range.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="CustomRange1" label="Gradient Range"
                            command="SetCustomRange1" number_of_elements="2" default_values="0 1">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                                   property="UseCustomRange1" value="1"/>
        </Hints>
        <Documentation>The gradient-magnitude axis range (minimum &lt; maximum).</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="BinWeighting" label="Bin Weighting"
                         command="SetBinWeighting" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Voxel Count"/>
          <Entry value="1" text="Log Voxel Count"/>
        </EnumerationDomain>
        <Documentation>How a bin weighs in the fit: its voxel count (the paper) or log(1 + count).</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="FittingMode" label="Fitting Mode"
                         command="SetFittingMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="One Round"/>
          <Entry value="1" text="Multi Round"/>
        </EnumerationDomain>
        <Documentation>One round fits from scratch; multi round inserts components into the (empty) model one round at a time.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="ComponentCountCriterion" label="Component Count"
                         command="SetComponentCountCriterion" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Fixed"/>
          <Entry value="1" text="BIC"/>
          <Entry value="2" text="Likelihood Gain"/>
        </EnumerationDomain>
        <Documentation>Fixed: exactly Maximum Components; BIC or Likelihood Gain: the data chooses, up to Maximum Components.</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="MaximumNumberOfComponents" label="Maximum Components"
                         command="SetMaximumNumberOfComponents" number_of_elements="1" default_values="6">
        <IntRangeDomain name="range" min="1" max="64"/>
        <Documentation>The number of Gaussians (Fixed) or its upper bound.</Documentation>
      </IntVectorProperty>

      <DoubleVectorProperty name="MinimumLikelihoodGain" label="Minimum Likelihood Gain"
                            command="SetMinimumLikelihoodGain" number_of_elements="1" default_values="0.02"
                            panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Nats per unit weight below which Likelihood Gain stops inserting.</Documentation>
      </DoubleVectorProperty>

      <IntVectorProperty name="NumberOfComponentsToInsert" label="Components To Insert"
                         command="SetNumberOfComponentsToInsert" number_of_elements="1" default_values="0"
                         panel_visibility="advanced">
        <IntRangeDomain name="range" min="0" max="64"/>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="FittingMode" value="1"/>
        </Hints>
        <Documentation>Multi round: components to insert (0: grow by the criterion).</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="Seed" label="Seed"
                         command="SetSeed" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Seed of greedy EM's candidate sampling (fits are reproducible).</Documentation>
      </IntVectorProperty>

      <IntVectorProperty name="SuggestOpacities" label="Suggest Opacities"
                         command="SetSuggestOpacities" number_of_elements="1" default_values="1"
                         panel_visibility="advanced">
        <BooleanDomain name="bool"/>
        <Documentation>Automatic peak opacities; ETFs that would fog the background start hidden.</Documentation>
      </IntVectorProperty>

      <StringVectorProperty name="TransferFunctionJSON" command="GetTransferFunctionJSON"
                            information_only="1">
        <SimpleStringInformationHelper/>
        <Documentation>The fitted ETF set as JSON text (for the representation's ETF Set).</Documentation>
      </StringVectorProperty>

      <IdTypeVectorProperty name="NumberOfSkippedVoxels" command="GetNumberOfSkippedVoxels"
                            information_only="1">
        <SimpleIdTypeInformationHelper/>
        <Documentation>Voxels left out of the last histogram (a feature not finite).</Documentation>
      </IdTypeVectorProperty>

      <OutputPort name="Histogram" index="0"/>
      <OutputPort name="Components" index="1"/>
      <Hints>
        <ShowInMenu category="Statistics"/>
        <View type="SpreadSheetView" port="1"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
