#!/usr/bin/env bash
# Remakes docs/images/erp.png, the README's picture: the paper's 256^3 checkerboard scene from
# eye (128,128,-64) at 127 degrees, and the Colin27 MRI from its anterior, both by ER through
# the golden model, side by side (OpenImageIO's oiiotool).
set -euo pipefail
cd "$(dirname "$0")/.."
erp=${ERP:-build/quick/app/erp}
[ -x "$erp" ] || bash scripts/build.sh quick
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$erp" render --phantom checker --precision fixed --size 384x384 --out "$work/paper.png"
"$erp" render --volume /usr/share/mricron/templates/ch2.nii.gz --precision fixed --size 384x384 \
  --out "$work/ch2.png"
mkdir -p docs/images
oiiotool "$work/paper.png" "$work/ch2.png" --mosaic:pad=8 2x1 -o docs/images/erp.png
echo "wrote docs/images/erp.png"
