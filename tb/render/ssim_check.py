"""Checks brdf-image-metrics against scikit-image on one pair of PNG images.

    /usr/bin/python3 ssim_check.py TOOL REFERENCE.png IMAGE.png... [-- TOOL ARGS...]

For each IMAGE, runs TOOL REFERENCE IMAGE [ARGS] and compares each figure
it prints with
scikit-image's: structural_similarity with the parameters of
model/render/metrics.h (11x11 Gaussian window, sigma 1.5, population
covariance, K1 0.01, K2 0.03), over the RGB values (data range 255,
channel_axis 2) and over the red channel as values in [0, 1] (data range
1); and peak_signal_noise_ratio. Exit 0 when every figure agrees within
1e-4, 1 (each difference on a line) when one does not, 2 on bad usage.
"""
import subprocess
import sys

import numpy as np
from PIL import Image
from skimage.metrics import peak_signal_noise_ratio, structural_similarity

TOLERANCE = 1e-4


def read_rgb(path):
    """The 8-bit RGB values of a PNG file (PIL, which scikit-image depends on)."""
    with Image.open(path) as im:
        return np.asarray(im.convert("RGB"))


def skimage_figures(ref, img):
    def ssim(a, b, data_range, channel_axis):
        return structural_similarity(a, b, gaussian_weights=True, sigma=1.5,
                                     use_sample_covariance=False, K1=0.01, K2=0.03,
                                     data_range=data_range, channel_axis=channel_axis)
    ua, ub = ref[:, :, 0] / 255.0, img[:, :, 0] / 255.0
    return {
        "psnr_rgb": peak_signal_noise_ratio(ref, img, data_range=255),
        "ssim_rgb": ssim(ref.astype(np.float64), img.astype(np.float64), 255, 2),
        "psnr_unit": peak_signal_noise_ratio(ua, ub, data_range=1),
        "ssim_unit": ssim(ua, ub, 1, None),
    }


def check(tool, ref_path, img_path, tool_args):
    """The number of figures that disagree, each printed; -1 if TOOL fails."""
    out = subprocess.run([tool, ref_path, img_path] + tool_args, capture_output=True, text=True)
    if out.returncode != 0:
        print(f"ssim_check.py: {tool} exited {out.returncode}: {out.stderr.strip()}", file=sys.stderr)
        return -1
    ours = dict((k, float(v)) for k, v in (line.split() for line in out.stdout.splitlines()))
    theirs = skimage_figures(read_rgb(ref_path), read_rgb(img_path))
    bad = 0
    for key, want in theirs.items():
        got = ours.get(key)
        if got is None or not abs(got - want) <= TOLERANCE:
            print(f"ssim_check.py: {img_path}: {key}: brdf-image-metrics {got}, "
                  f"scikit-image {want:.10g}")
            bad += 1
        else:
            print(f"{img_path}: {key}: brdf-image-metrics {got:.10g}, scikit-image {want:.10g}: agree")
    return bad


def main(argv):
    args = argv[1:]
    tool_args = []
    if "--" in args:
        tool_args = args[args.index("--") + 1:]
        args = args[:args.index("--")]
    if len(args) < 3:
        print("ssim_check.py: expected TOOL REFERENCE.png IMAGE.png... [-- TOOL ARGS...]",
              file=sys.stderr)
        return 2
    results = [check(args[0], args[1], img, tool_args) for img in args[2:]]
    if min(results) < 0:
        return 2
    return 1 if sum(results) else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
