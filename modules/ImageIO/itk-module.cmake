# Metadata for a later move into ITK's remote-module index; the build uses plain CMake targets.
itk_module(DcisoImageIO DESCRIPTION "Reading and checking 3D scalar images, DICOM series" DEPENDS DcisoCommon ITKIOImageBase ITKIONRRD ITKIONIFTI ITKIOMeta ITKIOGDCM)
