<ServerManagerConfiguration>
  <!-- The PreIntegrationPV plugin's proxies: the "Pre-integrated Volume" representation,
       the "PreIntegration Table" filter and the "Image stack (OpenImageIO)" reader. -->
  <ProxyGroup name="representations">
    <RepresentationProxy name="PreIntegratedVolumeRepresentation"
        class="vtkPVPreIntegratedVolumeRepresentation"
        processes="client|renderserver|dataserver"
        base_proxygroup="representations"
        base_proxyname="UniformGridVolumeRepresentation">
      <Documentation short_help="Volume rendering by pre-integrated 3D-texture slicing.">
        ParaView's Volume representation drawn by vtkPreIntegratedVolumeMapper.
      </Documentation>
      <IntVectorProperty name="PreIntegrationClassificationMode"
          command="SetPreIntegrationClassificationMode"
          number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Pre-integrated"/>
          <Entry value="1" text="Post-classification"/>
        </EnumerationDomain>
        <Documentation>Pre-integrated: each slab looked up in the 2D pre-integration table.
          Post-classification: one sample per slab, as a ray caster classifies.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PreIntegrationSampleDistance"
          command="SetPreIntegrationSampleDistance"
          number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Distance between samples along a ray in world units; 0: two samples per voxel. The slices lie SamplesPerSlab samples apart.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PreIntegrationSamplesPerSlab"
          command="SetPreIntegrationSamplesPerSlab"
          number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="8"/>
        <Documentation>Samples (pre-integrated sub-slabs) per slab; 0: automatic (8, 4 or 2 while at least 64 slices remain). The same samples in fewer slices.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PreIntegrationSkipEmptySpace"
          command="SetPreIntegrationSkipEmptySpace"
          number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Do not slice bricks whose opacity is zero (same picture).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="PreIntegrationInteractiveLOD"
          command="SetPreIntegrationInteractiveLOD"
          number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Interactive renders use 2, 4 or 8 times the slice spacing.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PreIntegrationMaximumGraphicsMemory"
          command="SetPreIntegrationMaximumGraphicsMemory"
          number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The largest volume texture, MiB; a volume beyond it (or beyond GL_MAX_3D_TEXTURE_SIZE) is drawn in bricks, the same picture. 0: half the video memory the driver reports, else 512.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PreIntegrationMaxMemory"
          command="SetPreIntegrationMaxMemory"
          number_of_elements="1" default_values="0" panel_visibility="advanced">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Graphics memory the volume's bricks may hold at once, MiB (VTK's MaxMemoryInBytes, times 0.75); bricks beyond it are uploaded again as they are drawn. 0: the video memory the driver reports (none reported: no limit).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="PreIntegrationNumberOfVolumeBricks"
          command="GetPreIntegrationNumberOfVolumeBricks"
          information_only="1" number_of_elements="1" default_values="0">
        <SimpleIntInformationHelper/>
      </IntVectorProperty>
      <IntVectorProperty name="PreIntegrationLastNumberOfBrickUploads"
          command="GetPreIntegrationLastNumberOfBrickUploads"
          information_only="1" number_of_elements="1" default_values="0">
        <SimpleIntInformationHelper/>
      </IntVectorProperty>
      <IntVectorProperty name="PreIntegrationLastNumberOfSlices"
          command="GetPreIntegrationLastNumberOfSlices"
          information_only="1" number_of_elements="1" default_values="0">
        <SimpleIntInformationHelper/>
      </IntVectorProperty>
      <DoubleVectorProperty name="PreIntegrationEffectiveSampleDistance"
          command="GetPreIntegrationEffectiveSampleDistance"
          information_only="1" number_of_elements="1" default_values="0">
        <SimpleDoubleInformationHelper/>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PreIntegrationTableRange"
          command="GetGlobalScalarRange"
          information_only="1" number_of_elements="2" default_values="0 -1">
        <SimpleDoubleInformationHelper/>
      </DoubleVectorProperty>
    </RepresentationProxy>

    <Extension name="UniformGridRepresentation">
      <RepresentationType subproxy="PreIntegratedVolumeRepresentation"
          text="Pre-integrated Volume"/>
      <SubProxy>
        <Proxy name="PreIntegratedVolumeRepresentation" proxygroup="representations"
            proxyname="PreIntegratedVolumeRepresentation"/>
        <!-- Colour map, opacity function, unit distance, shading and blend mode are the
             stock "Volume"'s. What this mapper does not do is not shared (and so keeps
             its default, which the mapper ignores without warning) nor shown. -->
        <ShareProperties subproxy="VolumeRepresentation">
          <Exception name="Input"/>
          <Exception name="Visibility"/>
          <Exception name="Representation"/>
          <Exception name="VolumeRenderingMode"/>
          <Exception name="GlobalIlluminationReach"/>
          <Exception name="VolumetricScatteringBlending"/>
          <Exception name="UseTransfer2D"/>
          <Exception name="UseGradientForTransfer2D"/>
          <Exception name="TransferFunction2D"/>
          <Exception name="ColorArray2Name"/>
          <Exception name="SelectColorArray2"/>
          <Exception name="ColorArray2Component"/>
          <Exception name="Anisotropy"/>
          <Exception name="SliceFunction"/>
          <Exception name="ShowIsosurfaces"/>
          <Exception name="IsosurfaceValues"/>
          <Exception name="UseSeparateOpacityArray"/>
          <Exception name="OpacityArrayName"/>
          <Exception name="OpacityComponent"/>
        </ShareProperties>
        <ExposedProperties>
          <PropertyGroup label="Pre-integrated Volume">
            <Property name="PreIntegrationClassificationMode"/>
            <Property name="PreIntegrationSampleDistance"/>
            <Property name="PreIntegrationSamplesPerSlab"/>
            <Property name="PreIntegrationSkipEmptySpace"/>
            <Property name="PreIntegrationInteractiveLOD"/>
            <Property name="PreIntegrationMaximumGraphicsMemory"/>
            <Property name="PreIntegrationMaxMemory"/>
            <!-- The stock controls, shared above, shown again under names of their own:
                 the stock ones are visible for "Volume" only. -->
            <Property name="ScalarOpacityUnitDistance"
                exposed_name="PreIntegrationScalarOpacityUnitDistance"/>
            <Property name="BlendMode" exposed_name="PreIntegrationBlendMode"/>
            <Property name="Shade" exposed_name="PreIntegrationShade"/>
            <Hints>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
                  property="Representation" value="Pre-integrated Volume"/>
            </Hints>
          </PropertyGroup>
          <Property name="PreIntegrationLastNumberOfSlices"/>
          <Property name="PreIntegrationEffectiveSampleDistance"/>
          <Property name="PreIntegrationTableRange"/>
          <Property name="PreIntegrationNumberOfVolumeBricks"/>
          <Property name="PreIntegrationLastNumberOfBrickUploads"/>
        </ExposedProperties>
      </SubProxy>
    </Extension>
  </ProxyGroup>

  <ProxyGroup name="filters">
    <SourceProxy name="PreIntegrationTable" class="vtkPVPreIntegrationTable"
        label="PreIntegration Table">
      <Documentation short_help="The 2D pre-integration table of a colour map and opacity.">
        Computes the N x N pre-integrated RGBA table (vtkPreIntegrationTable) of the colour
        map and opacity function over the input's scalar range (all ranks).
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups"><Group name="sources"/><Group name="filters"/></ProxyGroupDomain>
        <DataTypeDomain name="input_type"><DataType value="vtkImageData"/></DataTypeDomain>
        <InputArrayDomain name="input_array" attribute_type="point" number_of_components="1"/>
      </InputProperty>
      <ProxyProperty name="LookupTable" command="SetColorTransferFunction">
        <ProxyGroupDomain name="groups"><Group name="lookup_tables"/></ProxyGroupDomain>
      </ProxyProperty>
      <ProxyProperty name="ScalarOpacityFunction" command="SetScalarOpacityFunction">
        <ProxyGroupDomain name="groups"><Group name="piecewise_functions"/></ProxyGroupDomain>
      </ProxyProperty>
      <DoubleVectorProperty name="ScalarOpacityUnitDistance" command="SetScalarOpacityUnitDistance"
          number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SampleDistance" command="SetSampleDistance"
          number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>The slab length d of the table.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="TableSize" command="SetTableSize"
          number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="8192"/>
        <Documentation>N; 0: automatic (512 with an input).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="UseInputScalarRange" command="SetUseInputScalarRange"
          number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <DoubleVectorProperty name="ScalarRange" command="SetScalarRange"
          number_of_elements="2" default_values="0 255">
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility"
              property="UseInputScalarRange" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="Method" command="SetMethod"
          number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Exact"/>
          <Entry value="1" text="Integral functions"/>
          <Entry value="2" text="Brute force"/>
        </EnumerationDomain>
      </IntVectorProperty>
      <Hints><ShowInMenu category="PreIntegration"/></Hints>
    </SourceProxy>
  </ProxyGroup>

  <ProxyGroup name="sources">
    <SourceProxy name="OIIOImageStackReader" class="vtkPVOIIOImageStackReader"
        label="Image stack (OpenImageIO)">
      <Documentation short_help="A volume from a stack of 2D images (OpenImageIO).">
        Reads a directory of slices, a printf pattern with a range, or an explicit file
        list (TIFF, PNG, OpenEXR, JPEG, ...), keeping the pixel type (8/16-bit, float).
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName"
          number_of_elements="1" animateable="0">
        <FileListDomain name="files"/>
        <Documentation>A directory of slices, or one multi-image file.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="FileNames" command="AddFileName"
          clean_command="ClearFileNames" repeat_command="1"
          number_of_elements_per_command="1" number_of_elements="0" animateable="0">
        <Documentation>An explicit, ordered list of slice files (wins over the others).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="FilePattern" command="SetFilePattern"
          number_of_elements="1" default_values="" animateable="0">
        <Documentation>A printf pattern with one integer conversion, e.g. slice_%04d.png.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="FileRange" command="SetFileRange"
          number_of_elements="2" default_values="0 0"/>
      <DoubleVectorProperty name="DataSpacing" command="SetDataSpacing"
          number_of_elements="3" default_values="1 1 1"/>
      <DoubleVectorProperty name="DataOrigin" command="SetDataOrigin"
          number_of_elements="3" default_values="0 0 0"/>
      <IntVectorProperty name="UseFileSpacing" command="SetUseFileSpacing"
          number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>x/y spacing from the file's resolution when it records one.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="Component" command="SetComponent"
          number_of_elements="1" default_values="-1">
        <Documentation>-1: luminance, -2: all channels, k: channel k.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FileLowerLeft" command="SetFileLowerLeft"
          number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="tif tiff exr" file_description="Image stack (OpenImageIO)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>
