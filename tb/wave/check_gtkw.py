#!/usr/bin/env python3
"""A GTKWave save file against a waveform: check_gtkw.py SAVE VCD.

Every signal SAVE names (full hierarchical name, with its bit range as the
VCD declares it) exists in VCD. Exit 0, or 1 with one line "SAVE: what".
"""
import sys


def declared(vcd):
    names, scopes = set(), []
    with open(vcd, encoding="utf-8", errors="replace") as f:
        for line in f:
            tokens = line.split()
            if not tokens:
                continue
            if tokens[0] == "$scope" and len(tokens) >= 3:
                scopes.append(tokens[2])
            elif tokens[0] == "$upscope":
                scopes.pop()
            elif tokens[0] == "$var" and len(tokens) >= 6:
                name = tokens[4]
                if tokens[5].startswith("["):
                    name += tokens[5]
                names.add(".".join(scopes + [name]))
            elif tokens[0] == "$enddefinitions":
                break
    return names


def main():
    if len(sys.argv) != 3:
        print("usage: check_gtkw.py SAVE VCD", file=sys.stderr)
        sys.exit(2)
    save, vcd = sys.argv[1:]
    names = declared(vcd)
    count = 0
    with open(save, encoding="utf-8") as f:
        for line in f:
            line = line.strip()
            if not line or line[0] in "@-[*":
                continue
            if line not in names:
                print(f"{save}: {line}: not in {vcd}", file=sys.stderr)
                sys.exit(1)
            count += 1
    if count == 0:
        print(f"{save}: names no signal", file=sys.stderr)
        sys.exit(1)
    print(f"{save}: {count} signals, every one in {vcd}")


if __name__ == "__main__":
    main()
