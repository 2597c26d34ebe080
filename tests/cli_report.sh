#!/usr/bin/env bash
# `erp report` end to end at a small size: the page, every image it names, the figures' JSON,
# and the page rendered by headless Chromium to a screenshot that is not blank.
set -u
erp=$1
source "$(dirname "$0")/lib.sh"

R="$work/report"
run_ok "report at 32^3" "$erp" report --out "$R" --volume-size 32
check "index.html written, no partial folder left" bash -c "test -s '$R/index.html' && ! test -e '$R.partial'"
check "every image the page names exists and is a PNG" python3 -c "
import re, sys, os
page = open(sys.argv[1] + '/index.html').read()
names = re.findall(r'<img src=\"([^\"]+)\"', page)
assert len(names) == 4 * 4 + 4 * 4 + 3 + 1, len(names)  # figs 6-8, three plots, precision
for n in names:
    with open(os.path.join(sys.argv[1], n), 'rb') as f:
        assert f.read(8) == b'\x89PNG\r\n\x1a\n', n
" "$R"
check "figures' JSON: 4 scenes, ER nearer the truth than undersampling, eq. 13 and 14 bound ER, two merges the 9-tap tent, differences by depth, widths within the budget" python3 -c "
import json, sys
r = json.load(open(sys.argv[1] + '/report.json'))
assert len(r['scenes']) == 4
for s in r['scenes']:
    v = s['vs_reference']
    assert v['er']['psnr_db'] > v['under']['psnr_db'], s['id']
    assert s['rays_per_pixel'] >= 3
for row in r['work']['rows']:
    assert row['eq14'] * (31 / 32) ** 2 <= row['er'] <= row['eq13'], row
assert len(r['claim']['rows']) >= 3
m = r['cascaded_merges']
assert m['float_along_x'] == m['paper_along_x'], m['float_along_x']  # equation 6, exactly
assert all(abs(a - b) <= 2.0 ** -m['accum_bits'] for a, b in zip(m['fixed_along_x'], m['paper_along_x']))
d = r['depth']['rows']
assert len(d) >= 2 and all(row['pixels'] > 0 for row in d), d
assert sum(row['pixels'] for row in d) <= 64 * 64
p = r['precision']
assert p['defaults']['meets'] and p['joint']['meets'] and p['plot'] == 'precision.png'
assert all(p['joint']['formats'][k] <= p['defaults']['formats'][k] for k in p['defaults']['formats'])
" "$R"
page_screenshot "report" "$R/index.html"

expect_error "report: size too small" "--volume-size" report --out "$work/out/r" --volume-size 8
expect_error "report: no --out" "--out" report --volume-size 32

finish
