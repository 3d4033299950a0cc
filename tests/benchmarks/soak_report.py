#!/usr/bin/python3
"""The report of tests/benchmarks/soak_benchmark.sh.

Report mode: reads the RSS samples (wall_s, recording_s, rss_kB per line) and the
run's summary, prints a Markdown section: RSS at each mark of recording time, the
peak, the growth from the end of the first pass to the end, and the run's counts.
Docs mode (--update_docs=FILE --report=MD): puts the report into FILE between
the soak markers (replacing an earlier one), creating FILE if needed.
"""

import argparse
import re
import sys

BEGIN = "<!-- soak_benchmark.sh: begin (written by the script) -->"
END = "<!-- soak_benchmark.sh: end -->"
# "Flat": less growth than this from the end of the first pass to the end.
FLAT_FRACTION = 0.05


def read_samples(path):
    samples = []
    with open(path) as f:
        next(f)  # header
        for line in f:
            wall, recording, rss = line.split()
            samples.append((float(wall), float(recording), int(rss)))
    return samples


def at(samples, recording_s):
    """The first sample at or after 'recording_s' of recording (None if none)."""
    for sample in samples:
        if sample[1] >= recording_s:
            return sample
    return None


def mb(kb):
    return kb / 1024.


def report(args):
    samples = read_samples(args.samples)
    if len(samples) < 2:
        sys.exit(f"soak_report: {len(samples)} RSS samples in {args.samples}; "
                 "the run was too short to sample")
    summary = open(args.summary).read()
    marks = [float(m) for m in args.marks.split(",") if m]
    lines = ["## Soak", "", f"`{args.command.strip()}`: large_site_loop (seed 1), "
             f"{args.duration_s:g} s of recording, one pass of the path "
             f"{args.pass_s:g} s, sim_robot.lua, RSS sampled every "
             f"{samples[1][0] - samples[0][0]:.0f} s ({len(samples)} samples).", "",
             "| recording time | wall time | RSS |", "|---|---|---|"]
    # The progress line is printed every 0.5 s, so the last one may say 99.8 %:
    # the end of the recording is the first sample with the last progress seen.
    last = max(s[1] for s in samples)
    for mark in marks:
        sample = at(samples, min(mark, last))
        if sample is None:
            lines.append(f"| {mark:g} s | - | no sample |")
            continue
        lines.append(f"| {mark:g} s (sample at {sample[1]:.0f} s) | {sample[0]:.0f} s "
                     f"| {mb(sample[2]):.0f} MB |")
    peak = max(samples, key=lambda s: s[2])
    lines.append("")
    time_peak = re.search(r"max rss (\d+) kB", summary)
    lines.append(f"Peak of the samples: {mb(peak[2]):.0f} MB at {peak[1]:.0f} s of "
                 f"recording (wall {peak[0]:.0f} s)" +
                 (f"; peak RSS of the whole run (/usr/bin/time): "
                  f"{mb(int(time_peak.group(1))):.0f} MB." if time_peak else "."))
    first = at(samples, args.pass_s)
    end = at(samples, last)
    if first is not None and end[1] > first[1]:
        growth = end[2] - first[2]
        hours = (end[1] - first[1]) / 3600.
        flat = growth < FLAT_FRACTION * first[2]
        lines.append(
            f"After the first pass: {mb(first[2]):.0f} MB at {first[1]:.0f} s, "
            f"{mb(end[2]):.0f} MB at {end[1]:.0f} s: {mb(growth):+.0f} MB "
            f"({100. * growth / first[2]:+.1f} %, {mb(growth) / hours:+.0f} MB per "
            f"hour of recording): **{'flat' if flat else 'NOT flat'}** "
            f"(flat: < {100 * FLAT_FRACTION:.0f} % growth).")
    else:
        lines.append(f"The recording is shorter than one pass ({args.pass_s:g} s): "
                     "no verdict on flatness.")
    counts = [line.strip() for line in summary.splitlines()
              if re.match(r"\s*(local SLAM:|global SLAM:|\d+ scans, |state: )", line)]
    if counts:
        lines += ["", "The run's summary:", "", "```"] + counts + ["```"]
    print("\n".join(lines))


def update_docs(args):
    section = open(args.report).read().rstrip("\n")
    try:
        text = open(args.update_docs).read()
    except FileNotFoundError:
        text = ("# Benchmarks\n\nResults that benchmark scripts write themselves "
                "(each section says which script and command).\n")
    block = f"{BEGIN}\n{section}\n{END}"
    if BEGIN in text and END in text:
        head, rest = text.split(BEGIN, 1)
        text = head + block + rest.split(END, 1)[1]
    else:
        text = text.rstrip("\n") + "\n\n" + block + "\n"
    with open(args.update_docs, "w") as f:
        f.write(text)


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--samples")
    parser.add_argument("--summary")
    parser.add_argument("--duration_s", type=float)
    parser.add_argument("--pass_s", type=float)
    parser.add_argument("--marks", default="600,3600,7200")
    parser.add_argument("--command", default="tests/benchmarks/soak_benchmark.sh")
    parser.add_argument("--update_docs")
    parser.add_argument("--report")
    args = parser.parse_args()
    if args.update_docs:
        update_docs(args)
    else:
        report(args)


if __name__ == "__main__":
    main()
