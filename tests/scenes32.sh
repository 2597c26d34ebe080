# The 32^3 scenes the structural model's tests share (cli_sim.sh, cli_sections.sh): eyes beyond
# each face (major axis +z, -z, +x, -x, +y, -y, as "AXIS|OPTIONS"), the checker and a crop of
# Colin27, seen from 64 x 64 pixels.
# shellcheck disable=SC2034  # used by the scripts that source this
ch2=/usr/share/mricron/templates/ch2.nii.gz
eyes=(
  "+z|--eye 15.5,14,-12"
  "-z|--eye 15.5,17,44"
  "+x|--eye -12,15.5,17"
  "-x|--eye 44,14,15.5"
  "+y|--eye 15,-12,17 --up 0,0,1"
  "-y|--eye 16,44,15 --up 0,0,1"
)
checker="--phantom checker:32 --size 64x64 --look-at 15.5,15.5,15.5 --fov 70"
mri="--volume $ch2 --crop 74,92,74,32,32,32 --size 64x64 --look-at 15.5,15.5,15.5 --fov 70"
