#!/usr/bin/env python3
"""Where the instructions go: reads QEMU's `-d in_asm,exec,nochain` log of the profile build
of the bench firmware and prints each function's share of the executed instructions.

`profile.py LOG --lines ELF` prints each source line's share instead (through binutils'
`addr2line` on the ELF's debug information), for code that is all inlined into one function.
"""
import collections, re, subprocess, sys

sizes = {}      # translation block start -> instructions in it
instructions = {}  # translation block start -> the addresses of its instructions
counts = collections.Counter()
names = {}
block, start = None, None
with open(sys.argv[1], errors="replace") as log:
    for line in log:
        if line.startswith("IN:"):
            block, start = 0, None
        elif block is not None and re.match(r"0x[0-9a-f]+:", line):
            address = int(line.split(":")[0], 16)
            if start is None:
                start = address
                addresses = []
            addresses.append(address)
            block += 1
        elif block is not None and not line.strip():
            if start is not None:
                sizes[start] = block
                instructions[start] = addresses
            block = None
        elif line.startswith("Trace"):
            m = re.search(r"\[[0-9a-f]+/([0-9a-f]+)/[^\]]*\]\s*(\S*)", line)
            if m:
                pc = int(m.group(1), 16)
                counts[pc] += 1
                names[pc] = m.group(2) or hex(pc)
def demangle(name):
    """Legacy Rust mangling (_ZN<len><ident>...17h<hash>E) to a readable path."""
    if not name.startswith("_ZN"):
        return name
    parts, i = [], 3
    while i < len(name) and name[i].isdigit():
        j = i
        while name[j].isdigit():
            j += 1
        n = int(name[i:j])
        parts.append(name[j:j + n])
        i = j + n
    if parts and re.fullmatch(r"h[0-9a-f]{16}", parts[-1]):
        parts.pop()
    text = "::".join(parts)
    for code, ch in [("$LT$", "<"), ("$GT$", ">"), ("$u20$", " "), ("$C$", ","), ("$RF$", "&"), ("..", "::")]:
        text = text.replace(code, ch)
    return text.lstrip("_")


if "--lines" in sys.argv:
    elf = sys.argv[sys.argv.index("--lines") + 1]
    per_address = collections.Counter()
    for pc, n in counts.items():
        for address in instructions.get(pc, []):
            per_address[address] += n
    addresses = sorted(per_address)
    where = subprocess.run(["addr2line", "-e", elf] + [hex(a) for a in addresses],
                           capture_output=True, text=True, check=True).stdout.splitlines()
    per_line = collections.Counter()
    for address, line in zip(addresses, where):
        line = re.sub(r" \(discriminator \d+\)", "", line)
        line = re.sub(r"^.*?/(core/src/|core/vsqrt/src/|library/core/src/|examples/firmware/src/)", r"\1", line)
        per_line[line] += per_address[address]
    total = sum(per_line.values())
    def text(where):
        # The line itself, for the lines of this repository (paths from its root).
        path, _, number = where.rpartition(":")
        try:
            code = open("../../" + path).read().splitlines()[int(number) - 1].strip()
        except (OSError, ValueError, IndexError):
            return ""
        return "`" + code.replace("|", "\\|") + "`"
    print(f"| source line | code | share of {total} executed instructions |")
    print("| --- | --- | --- |")
    for line, n in per_line.most_common(15):
        print(f"| `{line}` | {text(line)} | {100 * n / total:.1f}% |")
    sys.exit(0)

per_function = collections.Counter()
for pc, n in counts.items():
    per_function[demangle(names[pc])] += n * sizes.get(pc, 0)
total = sum(per_function.values())
print(f"| function | share of {total} executed instructions |")
print("| --- | --- |")
for name, n in per_function.most_common(12):
    print(f"| `{name}` | {100 * n / total:.1f}% |")
