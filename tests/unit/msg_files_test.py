#!/usr/bin/env python3
"""The ROS 2 .msg files of idl/ros2/gpmppi_msgs declare the same fields and constants, in the same
order and with the same types, as the IDL the stack is built from: a ROS 2 node built from them
reads our samples byte for byte."""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1])
idl_dir = root / "gpmppi_msgs" / "msg"
msg_dir = root / "ros2" / "gpmppi_msgs" / "msg"

PRIMITIVES = {"float": "float32", "double": "float64", "boolean": "bool"}


def msg_type(idl_type):
    if idl_type in PRIMITIVES:
        return PRIMITIVES[idl_type]
    if "::" in idl_type:
        pkg, _, name = idl_type.split("::")
        return name if pkg == "gpmppi_msgs" else f"{pkg}/{name}"
    return idl_type


def idl_fields(text):
    text = re.sub(r"//[^\n]*", "", text)
    struct = re.search(r"struct\s+\w+\s*\{(.*?)\};", text, re.S).group(1)
    fields = []
    for decl in struct.split(";"):
        m = re.match(r"\s*([\w:]+)\s+(\w+)\s*(?:\[(\d+)\])?\s*$", decl)
        if m:
            t, name, n = m.groups()
            fields.append((msg_type(t) + (f"[{n}]" if n else ""), name))
    consts = [(msg_type(t), n, v) for t, n, v in re.findall(r"const\s+(\w+)\s+(\w+)\s*=\s*(\d+)", text)]
    return fields, consts


def msg_fields(text):
    fields, consts = [], []
    for line in text.splitlines():
        line = line.split("#")[0].strip()
        if not line:
            continue
        m = re.match(r"(\S+)\s+(\w+)\s*=\s*(\d+)$", line)
        if m:
            consts.append(m.groups())
            continue
        m = re.match(r"(\S+)\s+(\w+)$", line)
        if not m:
            raise SystemExit(f"cannot read line: {line}")
        fields.append(m.groups())
    return fields, consts


failures = 0
idl_names = sorted(p.stem for p in idl_dir.glob("*.idl"))
msg_names = sorted(p.stem for p in msg_dir.glob("*.msg"))
if idl_names != msg_names:
    print(f"FAIL: IDL types {idl_names} but .msg files {msg_names}")
    failures += 1
for name in idl_names:
    if name not in msg_names:
        continue
    i = idl_fields((idl_dir / f"{name}.idl").read_text())
    m = msg_fields((msg_dir / f"{name}.msg").read_text())
    if i != m:
        print(f"FAIL: {name}\n  idl: {i}\n  msg: {m}")
        failures += 1
print(f"{len(idl_names)} types compared, {failures} differ")
sys.exit(1 if failures else 0)
