# ParaView classes of the plugin (server-manager XML in PreIntegrationPV.xml).
vtk_module_add_module(PreIntegration::PVPreIntegration FORCE_STATIC
  CLASSES vtkPVPreIntegratedVolumeRepresentation vtkPVPreIntegrationTable vtkPVOIIOImageStackReader)
paraview_add_server_manager_xmls(XMLS PreIntegrationPV.xml)
