# Metadata for a later move into ITK's remote-module index; the build uses plain CMake targets.
itk_module(DcisoDigitalTopology DESCRIPTION "Euler characteristic of a digital object for each connectedness pair" DEPENDS DcisoCommon)
