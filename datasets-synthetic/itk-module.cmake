# Metadata for a later move into ITK's remote-module index; the build uses plain CMake targets.
itk_module(DcisoSyntheticDatasets DESCRIPTION "Analytic phantoms as ITK image sources with JSON sidecars" DEPENDS DcisoCommon ITKCommon)
