#!/usr/bin/env python3
"""One interface convention for every kernel: the INTERFACE pragmas of each Vitis top
(hls/<kernel>/<kernel>.cpp) describe exactly the ports of its RTL (hls/rtl/<kernel>.sv).

  axis P          P_TDATA, P_TVALID (the direction of TDATA) and P_TREADY (the other one)
  ap_none P       an input P as wide as P's C type
  ap_ctrl_hs      ap_start in, ap_done, ap_idle and ap_ready out (port=return)
  ap_ctrl_none    none of those four
Every parameter has one pragma, the return has one, and the RTL has no port beyond these and
ap_clk, ap_rst_n. Any other mode (s_axilite, bram, ...) is a port the RTL does not have.

Usage: check_interfaces.py [REPO_ROOT]; prints one line per kernel, exits 1 on any drift.
"""
import re
import sys
from pathlib import Path

KERNELS = [
    "ray_stepper", "sampler", "gradient_unit", "shader", "sample_gate", "compositor", "resampler",
    "merge_unit", "split_unit", "combine_unit"
]
C_WIDTHS = {
    "bool": 1, "int": 32, "std::int32_t": 32, "std::uint32_t": 32, "std::int64_t": 64,
    "std::uint64_t": 64, "std::uint16_t": 16, "std::int16_t": 16,
}
CONTROL = {"ap_start": "input", "ap_done": "output", "ap_idle": "output", "ap_ready": "output"}


def hls_top(path, kernel):
    """(parameters as {name: C type}, {port: mode}) of the top `void kernel(...)`."""
    text = path.read_text()
    match = re.search(r"^void %s\(([^)]*)\)\s*\{" % kernel, text, re.M)
    if not match:
        raise ValueError(f"{path}: no top 'void {kernel}(...)'")
    params = {}
    for decl in match.group(1).split(","):
        decl = " ".join(decl.split())
        name = re.search(r"(\w+)$", decl).group(1)
        params[name] = decl[: -len(name)].strip()
    body = text[match.end():]
    body = body[: body.find("\n}\n")]
    modes = {}
    for mode, port in re.findall(r"#pragma HLS INTERFACE mode=(\w+) port=(\w+)", body):
        if port in modes:
            raise ValueError(f"{path}: two INTERFACE pragmas for '{port}'")
        modes[port] = mode
    return params, modes


def rtl_ports(path, kernel):
    """{name: (direction, width or None when the range is not a number)} of `module kernel`."""
    text = path.read_text()
    match = re.search(r"module\s+%s\b.*?\((.*?)\);" % kernel, text, re.S)
    if not match:
        raise ValueError(f"{path}: no module '{kernel}'")
    ports = {}
    for direction, rng, name in re.findall(
            r"\b(input|output)\s+logic\s*(?:signed\s*)?(\[[^\]]*\])?\s*(\w+)", match.group(1)):
        width = 1
        if rng:
            bounds = re.fullmatch(r"\[\s*(\d+)\s*:\s*(\d+)\s*\]", rng)
            width = int(bounds.group(1)) - int(bounds.group(2)) + 1 if bounds else None
        ports[name] = (direction, width)
    return ports


def c_type_width(c_type):
    base = c_type.replace("const", "").replace("&", "").strip()
    return C_WIDTHS.get(base)


def check(kernel, root):
    params, modes = hls_top(root / "hls" / kernel / f"{kernel}.cpp", kernel)
    ports = rtl_ports(root / "hls" / "rtl" / f"{kernel}.sv", kernel)
    problems = []
    covered = {"ap_clk", "ap_rst_n"}
    for name in list(params) + ["return"]:
        if name not in modes:
            problems.append(f"'{name}' has no INTERFACE pragma")
    for port, mode in modes.items():
        if port != "return" and port not in params:
            problems.append(f"pragma names '{port}', which is not a parameter")
            continue
        if mode == "axis":
            signals = [f"{port}_TDATA", f"{port}_TVALID", f"{port}_TREADY"]
            missing = [s for s in signals if s not in ports]
            if missing:
                problems.append(f"axis '{port}': the RTL has no {', '.join(missing)}")
                continue
            data_dir, valid_dir, ready_dir = (ports[s][0] for s in signals)
            if valid_dir != data_dir or ready_dir == data_dir:
                problems.append(f"axis '{port}': TVALID/TREADY directions do not follow TDATA")
            covered.update(signals)
        elif mode == "ap_none":
            if port not in ports or ports[port][0] != "input":
                problems.append(f"ap_none '{port}': the RTL has no input '{port}'")
                continue
            want = c_type_width(params[port])
            if want is None:
                problems.append(f"ap_none '{port}': no width known for C type '{params[port]}'")
            elif ports[port][1] != want:
                problems.append(f"ap_none '{port}': {params[port]} is {want} bits, the RTL port "
                                f"{ports[port][1]}")
            covered.add(port)
        elif mode in ("ap_ctrl_hs", "ap_ctrl_none") and port == "return":
            present = [s for s in CONTROL if s in ports]
            if mode == "ap_ctrl_hs":
                for signal, direction in CONTROL.items():
                    if ports.get(signal, (None,))[0] != direction:
                        problems.append(f"ap_ctrl_hs: the RTL has no {direction} {signal}")
                covered.update(CONTROL)
            elif present:
                problems.append(f"ap_ctrl_none, but the RTL has {', '.join(present)}")
        else:
            problems.append(f"mode '{mode}' on '{port}': not part of the RTL's convention")
    extra = sorted(set(ports) - covered)
    if extra:
        problems.append(f"RTL ports no pragma describes: {', '.join(extra)}")
    return problems


def main():
    root = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent)
    failures = 0
    for kernel in KERNELS:
        try:
            problems = check(kernel, root)
        except ValueError as error:
            problems = [str(error)]
        print(f"{kernel}: {'ok' if not problems else 'DRIFT'}")
        for p in problems:
            print(f"  {p}")
        failures += bool(problems)
    print(f"{len(KERNELS) - failures} of {len(KERNELS)} kernels: pragmas describe the RTL's ports")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
