"""The two halves of src/python/dist.sh that are Python:

    python3 dist.py check OUT --llvm DIR       every wheel in OUT, checked as far as files allow
    python dist.py addons OUT --builder PATH   the Blender add-ons made from OUT's wheels
    python3 dist.py zip PACKAGE OUT.zip --version V   this machine's add-on (src/python/build.sh)

`check` reads each wheel's native module with LLVM's readers (rustup's llvm-tools: ELF, PE
and Mach-O alike): its format and architecture are the wheel tag's, it exports
`PyInit__native`, and it links only the system's libraries (and Windows' python3.dll):
nothing that a user's machine may lack. A manylinux2014 module asks no glibc symbol newer
than 2.17. It also checks the wheel's RECORD (every file's hash).

`addons` makes, with Blender's own extension builder (`blender_ext.py build
--split-platforms`), one Blender 4.2+ extension per platform from src/blender (its manifest
given every platform and wheel), and one legacy add-on zip per platform for Blender 3.x to
4.1, the module inside the add-on's folder as src/python/build.sh puts it.
"""

import argparse
import base64
import hashlib
import importlib.util
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import tomllib
import zipfile

ROOT = pathlib.Path(__file__).resolve().parents[2]
ADDON = ROOT / "src/blender"
ADDON_ID = "little_planet_blender"

# What a module may link, per system: the C library and what every install has.
LINUX = {"libc.so.6", "libm.so.6", "libgcc_s.so.1", "libpthread.so.0", "libdl.so.2", "librt.so.1",
         "ld-linux-x86-64.so.2", "ld-linux-aarch64.so.1"}
# (MSVC's build adds the C runtime: vcruntime140 ships with every Python and Blender, and
# the api-ms-win-* sets are Windows 10's own.)
WINDOWS = {"python3.dll", "kernel32.dll", "ntdll.dll", "msvcrt.dll", "advapi32.dll", "bcrypt.dll",
           "bcryptprimitives.dll", "userenv.dll", "ws2_32.dll", "vcruntime140.dll", "vcruntime140_1.dll"}
MACOS_DIRS = ("/usr/lib/", "/System/Library/Frameworks/")
# The wheel tag's architecture as each reader names it.
ARCH = {
    ("linux", "x86_64"): "EM_X86_64",
    ("linux", "aarch64"): "EM_AARCH64",
    ("windows", "amd64"): "IMAGE_FILE_MACHINE_AMD64",
    ("macos", "x86_64"): "Format: Mach-O 64-bit x86-64",
    ("macos", "arm64"): "Format: Mach-O arm64",
}


def fail(msg):
    sys.exit(f"src/python/dist.py: {msg}")


def addon_files(version):
    """The add-on's files from src/blender, name to text, with the crate's `version` (one
    source: Cargo.toml, which maturin and cargo metadata read) written into the manifest
    and `bl_info`."""
    files = {}
    for f in sorted(ADDON.glob("*")):
        if f.suffix not in (".py", ".toml"):
            continue
        text = f.read_text()
        if f.name == "blender_manifest.toml":
            text, n = re.subn(r"^(id = .*)$", rf'\1\nversion = "{version}"', text, count=1, flags=re.M)
        elif f.name == "__init__.py":
            numbers = ", ".join(str(int(p)) for p in version.split("."))
            text, n = re.subn(r"^bl_info = \{\n", f'bl_info = {{\n    "version": ({numbers}),\n', text, count=1, flags=re.M)
        else:
            n = 1
        if n != 1:
            fail(f"{f.name}: no place for the version")
        files[f.name] = text
    return files


def addon_zip(package, version, out):
    """`out`: the add-on for this machine, as src/python/build.sh makes it: src/blender's
    files and `package` (the Python package) in one folder, written whole or not at all."""
    tmp = out.with_name(out.name + ".part")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        for name, text in addon_files(version).items():
            z.writestr(f"{ADDON_ID}/{name}", text)
        for f in sorted(package.iterdir()):
            z.write(f, f"{ADDON_ID}/little_planet/{f.name}")
    tmp.replace(out)


def platform_tag(wheel):
    """A wheel's (first) platform tag: `manylinux2014_aarch64`, `win_amd64`, ..."""
    return wheel.name[: -len(".whl")].split("-")[-1].split(".")[0]


def wheel_platform(wheel):
    """(system, machine) of a wheel's file name, e.g. ('linux', 'aarch64')."""
    tag = platform_tag(wheel)
    if tag.startswith("win_"):
        return "windows", tag[4:]
    machine = re.sub(r"^(many)?linux(_\d+_\d+|\d+)?_|^macosx_\d+_\d+_", "", tag)
    return ("linux" if "linux" in tag else "macos" if tag.startswith("macosx") else tag), machine


def readobj(llvm, *args):
    return subprocess.run([str(llvm / "llvm-readobj"), *args], check=True, capture_output=True, text=True).stdout


def check_record(z, wheel):
    """Every file's hash and size in RECORD are the file's."""
    record = next(n for n in z.namelist() if n.endswith(".dist-info/RECORD"))
    for line in z.read(record).decode().splitlines():
        name, digest, size = line.rsplit(",", 2)
        if not digest:
            continue
        algo, want = digest.split("=", 1)
        data = z.read(name)
        got = base64.urlsafe_b64encode(hashlib.new(algo, data).digest()).rstrip(b"=").decode()
        if got != want or int(size) != len(data):
            fail(f"{wheel.name}: {name} does not match its RECORD line")


def check(out, llvm):
    wheels = sorted(out.glob("*.whl"))
    if not wheels:
        fail(f"no wheels in {out}")
    for wheel in wheels:
        system, machine = wheel_platform(wheel)
        with zipfile.ZipFile(wheel) as z:
            check_record(z, wheel)
            native = [n for n in z.namelist() if re.fullmatch(r"little_planet/_native.*\.(so|pyd)", n)]
            if len(native) != 1:
                fail(f"{wheel.name}: {len(native)} native modules, not one: {native}")
            with tempfile.TemporaryDirectory() as tmp:
                path = pathlib.Path(z.extract(native[0], tmp))
                text = readobj(llvm, "--file-headers", "--needed-libs", path)
                notes = []
                if system == "windows":
                    text += readobj(llvm, "--coff-imports", "--coff-exports", path)
                    libs = re.findall(r"^\s*Name: (\S+\.dll)\s*$", text, re.M | re.I)
                    exported = re.search(r"^\s*Name: PyInit__native\s*$", text, re.M)
                    bad = {lib for lib in libs if lib.lower() not in WINDOWS and not lib.lower().startswith("api-ms-win-")}
                elif system == "macos":
                    # LC_LOAD_DYLIB only (readobj's list also names the module's own LC_ID_DYLIB).
                    headers = subprocess.run(
                        [str(llvm / "llvm-objdump"), "--macho", "--private-headers", path],
                        check=True, capture_output=True, text=True,
                    ).stdout
                    libs = re.findall(r"cmd LC_LOAD_DYLIB\n.*\n\s+name (\S+)", headers)
                    minos = re.search(r"cmd LC_(?:VERSION_MIN_MACOSX|BUILD_VERSION)\n(?:.*\n)*?\s+(?:version|minos) (\d+)\.(\d+)", headers)
                    tag = re.search(r"macosx_(\d+)_(\d+)_", wheel.name)
                    if not minos or tuple(map(int, minos.groups())) > tuple(map(int, tag.groups())):
                        fail(f"{wheel.name}: the module needs macOS {minos and minos.groups()}, newer than its tag")
                    notes.append(f"macOS >= {'.'.join(minos.groups())}")
                else:
                    libs = re.findall(r"^\s+(\S+)\s*$", text.split("NeededLibraries [", 1)[1].split("]", 1)[0], re.M)
                if system != "windows":
                    symbols = subprocess.run(
                        # An ELF module's exports are its dynamic symbols.
                        [str(llvm / "llvm-nm"), "-g", "--defined-only", *(["-D"] if system == "linux" else []), path],
                        check=True, capture_output=True, text=True,
                    ).stdout
                    exported = re.search(r" T _?PyInit__native$", symbols, re.M)
                    if system == "linux":
                        bad = set(libs) - LINUX
                    else:
                        bad = {lib for lib in libs if not lib.startswith(MACOS_DIRS)}
                want = ARCH.get((system, machine))
                if want is None or want not in text:
                    fail(f"{wheel.name}: the module is not {system} {machine} ({want} not in its headers)")
                if not exported:
                    fail(f"{wheel.name}: the module does not export PyInit__native")
                if bad:
                    fail(f"{wheel.name}: the module links {sorted(bad)}, which a user's {system} may lack")
                if system == "linux" and "manylinux" in wheel.name:
                    versions = readobj(llvm, "--version-info", path)
                    glibc = max((tuple(map(int, v)) for v in re.findall(r"GLIBC_(\d+)\.(\d+)", versions)), default=(0, 0))
                    if glibc > (2, 17):
                        fail(f"{wheel.name}: the module asks glibc {glibc[0]}.{glibc[1]}, newer than manylinux2014's 2.17")
                    notes.append(f"glibc <= {glibc[0]}.{glibc[1]}")
        print(f"ok: {wheel.name}: {system} {machine}, exports PyInit__native, links {', '.join(libs + notes)}")


def load_builder(path):
    spec = importlib.util.spec_from_file_location("blender_ext", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def addons(out, builder):
    wheels = sorted(out.glob("*.whl"))
    if not wheels:
        fail(f"no wheels in {out}")
    versions = {w.name.split("-")[1] for w in wheels}
    if len(versions) != 1:
        fail(f"wheels of several versions: {sorted(versions)}")
    (declared,) = versions
    files = addon_files(declared)
    manifest = files.pop("blender_manifest.toml")
    ext = load_builder(builder)
    per_wheel = {}
    for w in wheels:
        per_wheel[w] = ext.blender_platforms_from_wheel_platform(platform_tag(w))
    platforms = sorted({p for ps in per_wheel.values() for p in ps})
    with tempfile.TemporaryDirectory() as tmp:
        stage = pathlib.Path(tmp) / ADDON_ID
        (stage / "wheels").mkdir(parents=True)
        for name, text in files.items():
            (stage / name).write_text(text)
        for w in wheels:
            shutil.copy(w, stage / "wheels")
        listed = ", ".join(f'"./wheels/{w.name}"' for w in wheels)
        text = re.sub(r"^platforms = .*$", "platforms = [" + ", ".join(f'"{p}"' for p in platforms) + "]",
                      manifest, flags=re.M) + f"wheels = [{listed}]\n"
        (stage / "blender_manifest.toml").write_text(text)
        subprocess.run([sys.executable, str(builder), "build", "--source-dir", str(stage),
                        "--output-dir", str(out), "--split-platforms"], check=True)
    for w, plats in per_wheel.items():
        for plat in plats:
            legacy = out / f"{ADDON_ID}_legacy-{declared}-{plat.replace('-', '_')}.zip"
            with zipfile.ZipFile(w) as src, zipfile.ZipFile(legacy, "w", zipfile.ZIP_DEFLATED) as z:
                for name, text in files.items():
                    z.writestr(f"{ADDON_ID}/{name}", text)
                z.writestr(f"{ADDON_ID}/blender_manifest.toml",
                           re.sub(r"^platforms = .*$", f'platforms = ["{plat}"]', manifest, flags=re.M))
                for name in src.namelist():
                    if name.startswith("little_planet/"):
                        z.writestr(f"{ADDON_ID}/{name}", src.read(name))
            print(f"ok: {legacy.name}")
    for plat in platforms:
        zip_path = out / f"{ADDON_ID}-{declared}-{plat.replace('-', '_')}.zip"
        if not zip_path.is_file():
            fail(f"Blender's builder made no {zip_path.name}")
        with zipfile.ZipFile(zip_path) as z:
            inside = [n for n in z.namelist() if n.startswith("wheels/")]
            # The builder leaves the source's lists and adds this platform's own.
            listed = tomllib.loads(z.read("blender_manifest.toml").decode())["build"]["generated"]
        if len(inside) != 1 or listed["platforms"] != [plat] or listed["wheels"] != ["./" + inside[0]]:
            fail(f"{zip_path.name}: holds {inside}, its generated lists are {listed}")
        print(f"ok: {zip_path.name}: {plat}, {inside[0]}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("check")
    c.add_argument("out", type=pathlib.Path)
    c.add_argument("--llvm", type=pathlib.Path, required=True, help="the folder with llvm-readobj and llvm-nm")
    a = sub.add_parser("addons")
    a.add_argument("out", type=pathlib.Path)
    a.add_argument("--builder", type=pathlib.Path, required=True, help="Blender's blender_ext.py")
    z = sub.add_parser("zip")
    z.add_argument("package", type=pathlib.Path, help="the Python package's folder")
    z.add_argument("out", type=pathlib.Path)
    z.add_argument("--version", required=True)
    args = ap.parse_args()
    if args.cmd == "check":
        check(args.out, args.llvm)
    elif args.cmd == "addons":
        addons(args.out, args.builder)
    else:
        addon_zip(args.package, args.version, args.out)


if __name__ == "__main__":
    main()
