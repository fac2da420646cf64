# Metadata for a later move into ITK's remote-module index; the build uses plain CMake targets.
itk_module(DcisoCommon DESCRIPTION "Connectedness pairs, atomic output files and resource checks")
