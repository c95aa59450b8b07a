<ServerManagerConfiguration>
  <ProxyGroup name="representations">
    <RepresentationProxy name="EllipsoidalGaussianVolumeRepresentation"
                         class="vtkEllipsoidalGaussianVolumeRepresentation"
                         processes="client|renderserver|dataserver"
                         base_proxygroup="representations"
                         base_proxyname="UniformGridVolumeRepresentation">
      <Documentation>
        The image volume representation with the ellipsoidal Gaussian
        transfer function ray caster (vtkEllipsoidalGaussianVolumeMapper).
      </Documentation>
      <StringVectorProperty name="ETFSet" label="ETF Set"
                            command="SetTransferFunctionJSON" number_of_elements="1" default_values="">
        <Hints>
          <Widget type="multi_line"/>
        </Hints>
        <Documentation>
          The ETF set as JSON text (schema v2): the TransferFunctionJSON of a
          Gaussian Mixture Histogram filter, edited or not. Saved in state files.
        </Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="IntegrationMode" label="Integration Mode"
                         command="SetIntegrationMode" number_of_elements="1" default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Analytic"/>
          <Entry value="1" text="Numerical"/>
          <Entry value="2" text="Point Sampled"/>
          <Entry value="3" text="Adaptive"/>
        </EnumerationDomain>
        <Documentation>Analytic: exact segment integral (erf); Numerical: tabulated erf; Point Sampled: the ETF sum at each sample; Adaptive (the mapper's default): the erf closed form only where an ETF is narrow against the feature change across a step, one midpoint evaluation elsewhere.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="GradientMagnitudeSource" label="Gradient Magnitude"
                         command="SetGradientMagnitudeSource" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Computed Per Sample"/>
          <Entry value="1" text="Uploaded Per Voxel"/>
          <Entry value="2" text="Automatic"/>
        </EnumerationDomain>
        <Documentation>Computed Per Sample: six more texture fetches a sample (the magnitude of the interpolated gradient). Uploaded Per Voxel: the histogram's voxel gradient magnitude uploaded beside the value (one fetch a sample, faster, 8 bytes a voxel on the GPU). Automatic (the mapper's default): Uploaded Per Voxel while that image fits in 1 GiB, Computed Per Sample beyond.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ETFSampleDistance" label="Sample Distance"
                            command="SetSampleDistance" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Distance between ray samples in world units; 0: from the image spacing.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="EmptySpaceSkipping" label="Empty Space Skipping"
                         command="SetEmptySpaceSkipping" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Leap over blocks the visible ETFs barely reach (at most 1/256 of optical depth left out per ray); where fewer than 1 in 16 blocks can be leapt the renderer does not skip.</Documentation>
      </IntVectorProperty>
    </RepresentationProxy>

    <Extension name="UniformGridRepresentation">
      <RepresentationType subproxy="EllipsoidalGaussianVolumeRepresentation"
                          text="Ellipsoidal Gaussian Volume"/>
      <SubProxy>
        <Proxy name="EllipsoidalGaussianVolumeRepresentation"
               proxygroup="representations"
               proxyname="EllipsoidalGaussianVolumeRepresentation"/>
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="Representation"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Ellipsoidal Gaussian Volume">
            <Property name="ETFSet"/>
            <Property name="IntegrationMode"/>
            <Property name="GradientMagnitudeSource"/>
            <Property name="ETFSampleDistance"/>
            <Property name="EmptySpaceSkipping"/>
          </PropertyGroup>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>
</ServerManagerConfiguration>
