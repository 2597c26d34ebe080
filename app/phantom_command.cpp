#include "app/phantom_command.h"

#include <cstdio>
#include <memory>

#include "reference/error.h"
#include "reference/phantom.h"
#include "reference/volume_io.h"

namespace erp::app {
namespace {

struct PhantomArgs {
  std::string spec, out;
};

bool ends_with(const std::string& s, const std::string& t) {
  return s.size() >= t.size() && s.compare(s.size() - t.size(), t.size(), t) == 0;
}

void run_phantom(const PhantomArgs& args) {
  const Volume v = make_phantom(args.spec);
  const bool nifti = ends_with(args.out, ".nii") || ends_with(args.out, ".nii.gz");
  const bool nrrd = ends_with(args.out, ".nrrd");
  const bool raw = ends_with(args.out, ".raw");
  if (!nifti && !nrrd && !raw) {
    throw InputError("phantom output '" + args.out + "' must end in .nrrd, .nii, .nii.gz or .raw");
  }
  if (nifti) {
    save_nifti(v, args.out, VoxelType::kUint8);
  } else if (nrrd) {
    save_nrrd(v, args.out, VoxelType::kUint8, true);
  } else {
    save_raw(v, args.out, VoxelType::kUint8, Endian::kLittle);
  }
}

}  // namespace

void add_phantom_command(CLI::App& app) {
  auto args = std::make_shared<PhantomArgs>();
  CLI::App* cmd = app.add_subcommand("phantom", "Write a built-in phantom as a volume file");
  cmd->add_option("spec", args->spec, "checker[:N[:CUBE]] or grid[:N[:PITCH]]")->required();
  cmd->add_option("--out", args->out, "Output .nrrd (gzip), .nii, .nii.gz or .raw (uint8)")
      ->required();
  cmd->callback([args] { run_phantom(*args); });
}

}  // namespace erp::app
