#ifndef dcisoHeaderChecks_h
#define dcisoHeaderChecks_h

#include <string>

namespace dciso
{
/** \brief Checks an image file's own header before ITK 5.2 reads it, where ITK would crash or
 * guess.
 *
 * ITK 5.2 aborts on a NRRD field line of 2,000 characters or more that it cannot parse (an
 * unknown field, a bad "sizes" or "space directions": a buffer overflow in NrrdIO's error path) and on a NIfTI sform or
 * qform holding a NaN (inside VNL); it turns a NaN NRRD spacing and a NIfTI pixdim of 0 into 1 mm; and it reads a file
 * whose data was cut short without an error. So, for NRRD (.nrrd, .nhdr), NIfTI-1 (.nii, .nii.gz) and MetaImage (.mha,
 * .mhd):
 *  - NRRD field lines no longer than MaximumNrrdHeaderLine (comments and key/value pairs may be
 *    longer: NrrdIO does not parse them);
 *  - every spacing (NRRD spacings or space directions, NIfTI pixdim 1-3) finite and positive;
 *  - the NIfTI qform and sform finite where their codes say they are used;
 *  - an uncompressed file (or its detached data file) holds all the bytes its header announces.
 * Throws std::runtime_error("...: why") naming the problem; other formats pass unchecked. */
void CheckHeaderBeforeItkReadsIt(const std::string & path);

/** Longest NRRD field line accepted: legitimate fields (sizes, space directions, spacings) stay far
 * below it, and ITK 5.2's NrrdIO crashed on unparsable ones from 2,000 characters on. */
constexpr std::size_t MaximumNrrdHeaderLine = 1024;

} // namespace dciso

#endif
