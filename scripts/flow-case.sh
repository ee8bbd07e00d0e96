#!/usr/bin/env bash
# flow-case.sh [options] CASE_DIR [WORK_DIR]
#
# Steady laminar pipe flow on a mesh, run with OpenFOAM's icoFoam (transient
# PISO, run until steady).  It was written for the `mergedPipes` model, a T-junction:
# pipe R=0.5 along x in [-2,2], branch pipe r=0.2 along z up to z=1.5, patches
# inlet, outlet, branch and walls.  It works for any mesh with one inlet and one or
# more pressure outlets.
#
# The polyMesh is COPIED from CASE_DIR into WORK_DIR (default CASE_DIR-flow).  It is
# taken from the latest time dir with polyMesh/faces, else from constant/polyMesh, and
# binary meshes are converted to ASCII.  WORK_DIR is wiped first, but only if it is
# empty or an earlier flow-case directory.  CASE_DIR is not modified.
#
# Boundary conditions:
#   inlet (-inlet)              U fixedValue uniform (U 0 0), p zeroGradient
#   outlet, branch (-outlets)   p fixedValue 0, U inletOutlet (inletValue 0)
#   every other patch           retyped to `wall`: U noSlip, p zeroGradient
# nu = 0.01, or nu = U*D/Re with -Re.  D is the hydraulic diameter of the inlet,
# 2*sqrt(A_inlet/pi); it is 0.997 for the faceted mergedPipes inlet (exactly 1 for a
# round one), so the default is Re ~ 100 (laminar).
#
# Time step.  Co is OpenFOAM's Courant number as icoFoam prints it:
# 0.5*deltaT*sum_f|phi_f|/V, maximum over the cells.  The rule is CoMax <= CO
# (-co, default 0.5).
#   * Start: deltaT0 = CO/(2U*c_max), where c = 0.5*sum_f|S_f|/V is computed per cell
#     from the mesh.  That is the Courant number per unit speed and unit deltaT for flow
#     normal to every face, an upper bound, and 2U is the Poiseuille peak speed.  This
#     covers the impulsive start.  The 99.5-percentile value of c is printed too.
#   * Control: every 15 s the script reads the CoMax that icoFoam printed for the
#     recent steps at the current deltaT.  If CoMax > CO, deltaT is set to
#     0.9*CO/CoMax*deltaT.  If CoMax < 0.8*CO, it is raised to that value, at most x2.
#     The change goes into system/controlDict (runTimeModifiable), so it takes
#     effect about 10 s later (fileModificationSkew).  The steps between the
#     change and that moment still run with the old deltaT, which is why the
#     margin is 10%.  The summary reports the CoMax of the whole run.
#   * -dt VAL fixes deltaT and turns the control off.
# endTime is -ft N flow-through times L/U (default 3; L = the largest bounding-box
# extent, 4 for mergedPipes) or -end T.  The run stops early (stopAt writeNow) as
# soon as the STEADY criterion holds and at least -min-ft flow-through times have
# run (default 1; -no-early-stop runs to endTime).  Only the last time is written.
# Schemes: Euler; div(phi,U) Gauss linearUpwind grad(U); laplacian Gauss linear
# limited corrected 0.5.  PISO: nCorrectors 2, nNonOrthogonalCorrectors 0 (-nonorth N).
# At steady state the explicit non-orthogonal part is converged anyway.
# Solvers: p GAMG tol 1e-7 relTol 0.01 (pFinal relTol 0); U smoothSolver
# symGaussSeidel tol 1e-9, far below the steady threshold.  So a U residual under
# 1e-5 means U stopped changing, not that the solver stopped iterating.
# Fluxes: surfaceFieldValue sum(phi) on the inlet and on each outlet, every step
# (WORK_DIR/postProcessing/flux_<patch>/0/surfaceFieldValue.dat).
#
# STEADY criterion, evaluated on the icoFoam log and the flux files:
#   (1) massImbalance = |inletFlux + sum of the outlet fluxes| / |inletFlux| < 1e-3
#       (-mass-tol), at the last step;
#   (2) fluxChange < 1e-4 (-flux-tol).  fluxChange is the largest, over the outlets, of
#       (max - min of the outlet flux over the last 10% of the simulated time)
#       divided by |inletFlux|.  The window needs >= 20 samples;
#   (3) maxURes < 1e-5 (-ures): the largest initial residual of Ux, Uy and Uz over
#       the last 10 time steps.
#   STEADY = (1) and (2) and (3).  With -either it is (1) and ((2) or (3)).
#   The default asks for both (2) and (3) because the U initial residual scales
#   with deltaT: on the 45k-tet mergedPipes mesh (deltaT 7e-4) it was below 1e-5
#   from t = 2.7, while the branch flux was still ~2% above its final value.
# FAILED: icoFoam exit status != 0, no "End", nan/inf, FOAM FATAL / FPE, or no
# flux data.  Anything else is NOT-STEADY.
#
# Output: a setup line, progress lines every -progress S seconds (default 30),
# the deltaT changes, then ONE summary line:
#   flow: steps= simTime= wallTime= finalUxRes= finalPRes= inletFlux= outletFlux=
#         branchFlux= massImbalance= fluxChange= maxURes= CoMax= deltaT=
#         => STEADY|NOT-STEADY|FAILED (reason)
#   finalUxRes/finalPRes are the initial residuals of the first Ux / p solve of the
#   last step, and wallTime is the wall time of the icoFoam run.  Fluxes are sum(phi)
#   (m^3/s; the inlet one is negative).  Extra outlets appear as <name>Flux=.
# Exit status: 0 STEADY, 1 NOT-STEADY, 3 FAILED, 2 usage or setup error.
# Logs: WORK_DIR/log.icoFoam, and WORK_DIR/log.flow-case (setup, deltaT changes,
# early stop).
#
# Options:
#   -U VAL         inlet speed (1)             -nu VAL   kinematic viscosity (0.01)
#   -Re VAL        set nu = U*D/Re instead of -nu
#   -co VAL        Courant limit CoMax (0.5)   -dt VAL   fixed deltaT, no control
#   -end T | -ft N endTime, or N flow-through times L/U (3)
#   -min-ft N      no early stop before N flow-through times (1)
#   -no-early-stop run to endTime
#   -inlet NAME    inlet patch (inlet)         -outlets "A B"  outlets (outlet branch)
#   -nonorth N     nNonOrthogonalCorrectors (0)
#   -ures X  -flux-tol X  -mass-tol X  -either    steady criterion (see above)
#   -progress S    seconds between progress lines (30)
# Needs only bash, python3 (standard library), awk, sed, grep and the OpenFOAM v1912
# binaries (Debian: /usr/bin/icoFoam).  WM_PROJECT_DIR=/usr/share/openfoam is
# exported unless it is already set.  The run is serial: one core.
set -euo pipefail

usage() { sed -n '2,91p' "$0"; }
U=1; NU=0.01; RE=""; CO=0.5; DT=""; ENDT=""; FT=3; MINFT=1; EARLY=1
INLET=inlet; OUTLETS="outlet branch"; NNONORTH=0
URES=1e-5; FLUXTOL=1e-4; MASSTOL=1e-3; PROGRESS=30
args=()
while [ $# -gt 0 ]; do
    case "$1" in
        -h|--help) usage; exit 0 ;;
        -U) U="$2"; shift 2 ;;
        -nu) NU="$2"; shift 2 ;;
        -Re) RE="$2"; shift 2 ;;
        -co) CO="$2"; shift 2 ;;
        -dt) DT="$2"; shift 2 ;;
        -end) ENDT="$2"; shift 2 ;;
        -ft) FT="$2"; shift 2 ;;
        -min-ft) MINFT="$2"; shift 2 ;;
        -no-early-stop) EARLY=0; shift ;;
        -either) export FLOW_EITHER=1; shift ;;
        -inlet) INLET="$2"; shift 2 ;;
        -outlets) OUTLETS="$2"; shift 2 ;;
        -nonorth) NNONORTH="$2"; shift 2 ;;
        -ures) URES="$2"; shift 2 ;;
        -flux-tol) FLUXTOL="$2"; shift 2 ;;
        -mass-tol) MASSTOL="$2"; shift 2 ;;
        -progress) PROGRESS="$2"; shift 2 ;;
        -*) echo "flow-case: unknown option $1" >&2; usage >&2; exit 2 ;;
        *) args+=("$1"); shift ;;
    esac
done
[ ${#args[@]} -ge 1 ] && [ ${#args[@]} -le 2 ] || { usage >&2; exit 2; }
src="${args[0]%/}"
work="${args[1]:-$src-flow}"; work="${work%/}"
for v in U NU CO FT MINFT URES FLUXTOL MASSTOL PROGRESS NNONORTH ${RE:+RE} ${DT:+DT} ${ENDT:+ENDT}; do
    python3 -c "import sys; x=float(sys.argv[1]); assert x==x and x>=0" "${!v}" 2>/dev/null \
        || { echo "flow-case: bad value for $v: '${!v}'" >&2; exit 2; }
done
for v in U NU CO FT PROGRESS ${RE:+RE} ${DT:+DT} ${ENDT:+ENDT}; do
    python3 -c "import sys; assert float(sys.argv[1]) > 0" "${!v}" 2>/dev/null \
        || { echo "flow-case: $v must be > 0" >&2; exit 2; }
done

export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"
command -v icoFoam >/dev/null || { echo "flow-case: icoFoam not found (apt-get install openfoam)" >&2; exit 2; }
[ -f "$WM_PROJECT_DIR/etc/controlDict" ] || { echo "flow-case: $WM_PROJECT_DIR/etc/controlDict missing" >&2; exit 2; }

# ---------------------------------------------------------------- mesh copy
mesh=""
for d in $(for x in "$src"/*/polyMesh; do x="${x%/polyMesh}"; x="${x##*/}"; [[ $x =~ ^[0-9.eE+-]+$ ]] && echo "$x"; done | sort -g -r); do
    if ls "$src/$d/polyMesh/faces"* >/dev/null 2>&1; then mesh="$src/$d/polyMesh"; break; fi
done
[ -n "$mesh" ] || mesh="$src/constant/polyMesh"
ls "$mesh/faces"* >/dev/null 2>&1 || { echo "flow-case: no polyMesh in $src" >&2; exit 2; }
if [ -e "$work" ]; then
    [ "$(cd "$work" && pwd -P)" != "$(cd "$src" && pwd -P)" ] || { echo "flow-case: WORK_DIR is CASE_DIR" >&2; exit 2; }
    [ -f "$work/.flow-case" ] || [ -z "$(ls -A "$work")" ] \
        || { echo "flow-case: $work exists and is not a flow-case directory; not touching it" >&2; exit 2; }
    rm -rf "$work"
fi
mkdir -p "$work/constant" "$work/system" "$work/0"
touch "$work/.flow-case"
cp -r "$mesh" "$work/constant/polyMesh"
rm -rf "$work/constant/polyMesh/sets"
flog="$work/log.flow-case"; : > "$flog"

header() {  # CLASS OBJECT LOCATION
    printf 'FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       %s;\n    location    "%s";\n    object      %s;\n}\n' "$1" "$3" "$2"
}
write_controlDict() {  # DT ENDT
    { header dictionary controlDict system; cat <<EOF
application     icoFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         $2;
deltaT          $1;
writeControl    runTime;
writeInterval   $2;
purgeWrite      0;
writeFormat     ascii;
writePrecision  10;
writeCompression off;
timeFormat      general;
timePrecision   10;
runTimeModifiable true;
functions
{
EOF
      for p in $INLET $OUTLETS; do cat <<EOF
    flux_$p
    {
        type            surfaceFieldValue;
        libs            ("libfieldFunctionObjects.so");
        writeControl    timeStep;
        writeInterval   1;
        log             false;
        writeFields     false;
        regionType      patch;
        name            $p;
        operation       sum;
        fields          (phi);
    }
EOF
      done
      echo "}"
    } > "$work/system/controlDict.tmp"
    mv "$work/system/controlDict.tmp" "$work/system/controlDict"
}
write_controlDict 1 1
{ header dictionary fvSchemes system; cat <<'EOF'
ddtSchemes      { default Euler; }
gradSchemes     { default Gauss linear; }
divSchemes      { default none; div(phi,U) Gauss linearUpwind grad(U); }
laplacianSchemes { default Gauss linear limited corrected 0.5; }
interpolationSchemes { default linear; }
snGradSchemes   { default limited corrected 0.5; }
EOF
} > "$work/system/fvSchemes"
{ header dictionary fvSolution system; cat <<EOF
solvers
{
    p
    {
        solver          GAMG;
        smoother        DIC;
        tolerance       1e-07;
        relTol          0.01;
    }
    pFinal
    {
        \$p;
        relTol          0;
    }
    U
    {
        solver          smoothSolver;
        smoother        symGaussSeidel;
        tolerance       1e-09;
        relTol          0;
    }
}
PISO
{
    nCorrectors              2;
    nNonOrthogonalCorrectors $NNONORTH;
    pRefCell                 0;
    pRefValue                0;
}
EOF
} > "$work/system/fvSolution"
if grep -qs "format *binary" "$work"/constant/polyMesh/points* "$work"/constant/polyMesh/faces* \
        "$work"/constant/polyMesh/owner* "$work"/constant/polyMesh/neighbour*; then
    foamFormatConvert -case "$work" -constant > "$work/log.foamFormatConvert" 2>&1 \
        || { echo "flow-case: foamFormatConvert failed (see $work/log.foamFormatConvert)" >&2; exit 2; }
fi

# ------------------------------------------------ mesh analysis (python, stdlib)
# Prints: nCells D L inletArea cRef cMax nx ny nz  and retypes the patches.
meshinfo=$(python3 - "$work/constant/polyMesh" "$INLET" "$OUTLETS" <<'PY'
import gzip, math, os, re, sys
pm, inlet, outlets = sys.argv[1], sys.argv[2], sys.argv[3].split()

def rd(name):
    p = os.path.join(pm, name)
    if os.path.exists(p):
        return open(p, errors="replace").read()
    return gzip.open(p + ".gz", "rt", errors="replace").read()

def body(txt):
    txt = re.sub(r"/\*.*?\*/", "", txt, flags=re.S)
    txt = re.sub(r"//[^\n]*", "", txt)
    i = txt.find("FoamFile")
    return txt[txt.index("}", i) + 1:] if i >= 0 else txt

def labels(name):
    b = body(rd(name))
    m = re.search(r"(\d+)\s*\(", b)
    if m is None:              # uniform list "N{v}"
        return []
    n = int(m.group(1))
    v = b[m.end():b.index(")", m.end())].split()
    return [int(x) for x in v[:n]]

pb = body(rd("points"))
m = re.search(r"(\d+)\s*\(", pb)
n = int(m.group(1))
vals = re.findall(r"\(\s*(\S+)\s+(\S+)\s+(\S+?)\s*\)", pb[m.end():])
P = [(float(a), float(b), float(c)) for a, b, c in vals[:n]]
ftxt = rd("faces")
fb = body(ftxt)
if re.search(r"class\s+faceCompactList", ftxt[:2000]):
    lists = re.findall(r"\d+\s*\(([^()]*)\)", fb)
    offs = [int(x) for x in lists[0].split()]
    idx = [int(x) for x in lists[1].split()]
    F = [idx[offs[i]:offs[i + 1]] for i in range(len(offs) - 1)]
else:
    m = re.search(r"\d+\s*\(", fb)
    F = [[int(x) for x in s.split()] for s in re.findall(r"\d+\s*\(([^()]*)\)", fb[m.end():])]
own = labels("owner")
nei = labels("neighbour")
mm = re.search(r"nCells:\s*(\d+)", rd("owner"))
nc = int(mm.group(1)) if mm else max(own) + 1

bnd = rd("boundary")
head_end = bnd.index("}", bnd.index("FoamFile")) + 1
patches = []
for m in re.finditer(r"(\w+)\s*\{([^{}]*)\}", bnd[head_end:]):
    d = m.group(2)
    patches.append((m.group(1), int(re.search(r"nFaces\s+(\d+)", d).group(1)),
                    int(re.search(r"startFace\s+(\d+)", d).group(1))))
names = [p[0] for p in patches]
for want in [inlet] + outlets:
    if want not in names:
        sys.exit("flow-case: patch '%s' not in the mesh (patches: %s)" % (want, " ".join(names)))
    if next(p for p in patches if p[0] == want)[1] == 0:
        sys.exit("flow-case: patch '%s' has no faces" % want)

# face area vectors / centres (triangle fan about the vertex average, like OpenFOAM)
V = [0.0] * nc
A = [0.0] * nc
Sarea = {}
pstart = {p[0]: (p[2], p[2] + p[1]) for p in patches}
isb, ie = pstart[inlet]
Sin = [0.0, 0.0, 0.0]
Ain = 0.0
nint = len(nei)
for fi, f in enumerate(F):
    k = len(f)
    cx = sum(P[v][0] for v in f) / k
    cy = sum(P[v][1] for v in f) / k
    cz = sum(P[v][2] for v in f) / k
    sx = sy = sz = wx = wy = wz = at = 0.0
    for j in range(k):
        a = P[f[j]]
        b = P[f[(j + 1) % k]]
        ux, uy, uz = a[0] - cx, a[1] - cy, a[2] - cz
        vx, vy, vz = b[0] - cx, b[1] - cy, b[2] - cz
        nx = 0.5 * (uy * vz - uz * vy)
        ny = 0.5 * (uz * vx - ux * vz)
        nz = 0.5 * (ux * vy - uy * vx)
        sx += nx; sy += ny; sz += nz
        ta = math.sqrt(nx * nx + ny * ny + nz * nz)
        at += ta
        wx += ta * (cx + a[0] + b[0]); wy += ta * (cy + a[1] + b[1]); wz += ta * (cz + a[2] + b[2])
    if at > 0:
        fx, fy, fz = wx / (3 * at), wy / (3 * at), wz / (3 * at)
    else:
        fx, fy, fz = cx, cy, cz
    mag = math.sqrt(sx * sx + sy * sy + sz * sz)
    dv = (fx * sx + fy * sy + fz * sz) / 3.0
    o = own[fi]
    V[o] += dv
    A[o] += mag
    if fi < nint:
        c = nei[fi]
        V[c] -= dv
        A[c] += mag
    elif isb <= fi < ie:
        Sin[0] += sx; Sin[1] += sy; Sin[2] += sz
        Ain += mag
bad = sum(1 for v in V if not v > 0)
if bad:
    sys.exit("flow-case: %d cells with non-positive volume" % bad)
c = sorted(0.5 * A[i] / V[i] for i in range(nc))
cref = c[min(nc - 1, int(0.995 * nc))]
lo = [min(p[i] for p in P) for i in range(3)]
hi = [max(p[i] for p in P) for i in range(3)]
L = max(hi[i] - lo[i] for i in range(3))
D = 2.0 * math.sqrt(Ain / math.pi)
sm = math.sqrt(sum(x * x for x in Sin)) or 1.0
nrm = [x / sm for x in Sin]          # outward normal of the inlet

# retype: inlet/outlets -> patch, everything else -> wall
def retype(m):
    d = re.sub(r"\n\s*(physicalType|inGroups)[^;]*;", "", m.group(2))
    t = "patch" if m.group(1) in [inlet] + outlets else "wall"
    d = re.sub(r"type\s+\w+;", "type            %s;" % t, d)
    return m.group(1) + "\n    {" + d + "}"
new = bnd[:head_end] + re.sub(r"(\w+)\s*\{([^{}]*)\}", retype, bnd[head_end:])
for ext in ("", ".gz"):
    if os.path.exists(os.path.join(pm, "boundary" + ext)):
        os.remove(os.path.join(pm, "boundary" + ext))
open(os.path.join(pm, "boundary"), "w").write(new)
walls = [p[0] for p in patches if p[0] not in [inlet] + outlets]
print(nc, "%.6g %.6g %.6g %.6g %.6g" % (D, L, Ain, cref, c[-1]),
      "%.6f %.6f %.6f" % tuple(nrm), ",".join(walls) or "-")
PY
) || { echo "flow-case: mesh analysis failed" >&2; exit 2; }
read -r NCELLS DIAM LEN AIN CREF CMAX NX _ _ WALLS <<< "$meshinfo"

# ---------------------------------------------------------------- parameters
params=$(python3 - "$U" "$NU" "$RE" "$CO" "$DT" "$ENDT" "$FT" "$DIAM" "$LEN" "$CREF" "$CMAX" "$NX" <<'PY'
import math, sys
U, nu, Re, co, dt, endt, ft, D, L, cref, cmax, nx = sys.argv[1:]
U, co, ft, D, L, cref, cmax, nx = map(float, (U, co, ft, D, L, cref, cmax, nx))
nu = U * D / float(Re) if Re else float(nu)
Re = U * D / nu
fixed = 1 if dt else 0
if dt:
    dt = float(dt)
else:
    # start from the strict bound (max over the cells, 2U); the Courant control
    # in the run loop raises it to the target once icoFoam reports CoMax
    dt = co / (2.0 * U * cmax)
    e = math.floor(math.log10(dt))
    dt = math.floor(dt / 10 ** (e - 2) * (1 + 1e-9)) * 10 ** (e - 2)   # 3 digits, rounded down
endt = float(endt) if endt else ft * L / U
print("%.6g %.6g %.6g %.6g %d %.4g %.4g" % (nu, Re, dt, endt, fixed, co / (2 * U * cref), nx))
PY
)
read -r NU RE DT ENDT DTFIXED DTREF NXIN <<< "$params"
python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) < -0.999 else 1)" "$NXIN" \
    || echo "flow-case: warning: inlet '$INLET' normal is not -x (outward normal x-component $NXIN); U is still (U 0 0)" >&2
write_controlDict "$DT" "$ENDT"

{ header volVectorField U 0; cat <<EOF
dimensions      [0 1 -1 0 0 0 0];
internalField   uniform (0 0 0);
boundaryField
{
    ".*"        { type noSlip; }
    $INLET      { type fixedValue; value uniform ($U 0 0); }
EOF
  for p in $OUTLETS; do echo "    $p      { type inletOutlet; inletValue uniform (0 0 0); value uniform (0 0 0); }"; done
  echo "}"
} > "$work/0/U"
{ header volScalarField p 0; cat <<EOF
dimensions      [0 2 -2 0 0 0 0];
internalField   uniform 0;
boundaryField
{
    ".*"        { type zeroGradient; }
EOF
  for p in $OUTLETS; do echo "    $p      { type fixedValue; value uniform 0; }"; done
  echo "}"
} > "$work/0/p"
{ header dictionary transportProperties constant
  echo "nu              [0 2 -1 0 0 0 0] $NU;"
} > "$work/constant/transportProperties"

# ----------------------------------------------------- log / flux analysis
cat > "$work/flow-analyse.py" <<'PY'
# flow-analyse.py MODE WORK INLET "OUTLETS" URES FLUXTOL MASSTOL MINTIME [RC WALL]
# MODE monitor [DT CO FIXED ALLOWED]: key=value lines: progress line, t, co
#              (CoMax of the steps run with deltaT DT), newdt (Courant
#              control; empty: keep), stop (1: steady and t >= MINTIME).
# MODE final:    the summary line, exit 0 STEADY / 1 NOT-STEADY / 3 FAILED.
import math, os, re, sys
mode, work, inlet, outlets = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4].split()
ures, fluxtol, masstol, mintime = map(float, sys.argv[5:9])
rc = sys.argv[9] if len(sys.argv) > 9 else "0"
wall = sys.argv[10] if len(sys.argv) > 10 else "-"
logf = os.path.join(work, "log.icoFoam")
K = 10                                  # steps for the residual criterion
either = os.environ.get("FLOW_EITHER", "0") == "1"

def readlog(tail=None):
    try:
        with open(logf, "rb") as fh:
            if tail:
                fh.seek(0, 2)
                fh.seek(max(0, fh.tell() - tail))
            return fh.read().decode(errors="replace")
    except OSError:
        return ""

def steps_of(txt):
    """list of dicts per complete time step: t, co, Ux.., p (first solve)"""
    out = []
    blocks = re.split(r"^Time = ", txt, flags=re.M)
    for b in blocks[1:]:
        if "ExecutionTime" not in b:      # incomplete (still running)
            continue
        s = {"t": float(b.split(None, 1)[0])}
        m = re.search(r"Courant Number mean: \S+ max: (\S+)", b)
        if m:
            s["co"] = float(m.group(1))
        for f, r in re.findall(r"Solving for (\w+), Initial residual = ([^,\s]+)", b):
            s.setdefault(f, float(r))
        out.append(s)
    return out

def flux(p):
    d = os.path.join(work, "postProcessing", "flux_" + p)
    ts, qs = [], []
    if not os.path.isdir(d):
        return ts, qs
    for t0 in sorted(os.listdir(d), key=lambda x: float(x) if re.match(r"^[-\d.eE+]+$", x) else 0):
        fn = os.path.join(d, t0, "surfaceFieldValue.dat")
        if not os.path.exists(fn):
            continue
        for line in open(fn, errors="replace"):
            if line.startswith("#"):
                continue
            w = line.split()
            if len(w) >= 2:
                try:
                    t, q = float(w[0]), float(w[1])
                except ValueError:
                    continue
                if ts and t <= ts[-1]:        # restart overlap
                    while ts and ts[-1] >= t:
                        ts.pop(); qs.pop()
                ts.append(t); qs.append(q)
    return ts, qs

def judge(steps):
    r = {}
    last = steps[-K:]
    r["maxURes"] = max((s.get(c, 0.0) for s in last for c in ("Ux", "Uy", "Uz")), default=float("nan"))
    r["Ux"] = steps[-1].get("Ux", float("nan")) if steps else float("nan")
    r["p"] = steps[-1].get("p", float("nan")) if steps else float("nan")
    r["t"] = steps[-1]["t"] if steps else 0.0
    ti, qi = flux(inlet)
    F = {p: flux(p) for p in outlets}
    r["qin"] = qi[-1] if qi else float("nan")
    r["q"] = {p: (F[p][1][-1] if F[p][1] else float("nan")) for p in outlets}
    tot = r["qin"] + sum(r["q"].values())
    r["mass"] = abs(tot) / abs(r["qin"]) if qi and r["qin"] != 0 else float("nan")
    change = 0.0
    ok_window = bool(qi)
    for p in outlets:
        ts, qs = F[p]
        if not ts:
            ok_window = False
            continue
        tw = ts[-1] - 0.1 * ts[-1]
        w = [q for t, q in zip(ts, qs) if t >= tw]
        if len(w) < 20:
            ok_window = False
        change = max(change, (max(w) - min(w)) / abs(r["qin"]) if w and r["qin"] else float("inf"))
    r["change"] = change if ok_window else float("nan")
    ures_ok = len(last) >= K and r["maxURes"] < ures
    flux_ok = ok_window and r["change"] < fluxtol
    if either:
        r["steady"] = bool(r["mass"] < masstol and (ures_ok or flux_ok))
    else:
        r["steady"] = bool(r["mass"] < masstol and ures_ok and flux_ok)
    return r

def g(x):
    return "%.4g" % x if isinstance(x, float) else str(x)

if mode == "monitor":
    # argv[9:]: current deltaT, target Co, fixed(0/1), controller allowed(0/1)
    curdt, target = float(sys.argv[9]), float(sys.argv[10])
    fixed, allowed = sys.argv[11] == "1", sys.argv[12] == "1"
    steps = steps_of(readlog(tail=1500000))
    if not steps:
        print("progress=flow: progress: starting")
        sys.exit(0)
    r = judge(steps)
    # Courant numbers of the steps that ran with the current deltaT
    cur = [s["co"] for a, s in zip(steps, steps[1:])
           if "co" in s and abs((s["t"] - a["t"]) - curdt) <= 1e-6 * curdt]
    cur = cur[-200:]                      # recent steps only
    co_now = max(cur) if cur else float("nan")
    newdt = ""
    if not fixed and allowed and len(cur) >= 20:
        f = 0.0
        if co_now > target:
            f = 0.9 * target / co_now
        elif co_now < 0.8 * target:
            f = min(2.0, 0.9 * target / co_now)
        if f:
            d = curdt * f
            e = math.floor(math.log10(d))
            d = math.floor(d / 10 ** (e - 2) * (1 + 1e-9)) * 10 ** (e - 2)   # 3 digits, down
            newdt = "%.3g" % d
    cos = [s["co"] for s in steps[-50:] if "co" in s]
    print("progress=flow: progress: t=%s step=%s deltaT=%s CoMax=%s Ux=%s p=%s inlet=%s %s mass=%s "
          "fluxChange=%s%s" % (
        g(r["t"]), os.environ.get("FLOW_STEP", "?"), g(curdt), g(max(cos)) if cos else "-", g(r["Ux"]),
        g(r["p"]), g(r["qin"]), " ".join("%s=%s" % (p, g(q)) for p, q in r["q"].items()), g(r["mass"]),
        g(r["change"]), " (steady)" if r["steady"] else ""))
    print("t=%s" % r["t"])
    print("co=%s" % (g(co_now)))
    print("newdt=%s" % newdt)
    print("stop=%d" % (1 if r["steady"] and r["t"] >= mintime else 0))
    sys.exit(0)

# final
txt = readlog()
steps = steps_of(txt)
nan = bool(re.search(r"\bnan\b|\binf\b", txt, re.I))
fatal = ("FOAM FATAL" in txt or "sigFpe::sigHandler" in txt
         or re.search(r"^(?!trapFpe).*Floating point exception", txt, re.M) is not None)
ended = re.search(r"^End\s*$", txt, re.M) is not None
r = judge(steps) if steps else None
n = len(steps)
cos = [s["co"] for s in steps if "co" in s]
# deltaT of the last step, from the last two step times
dtl = "%.4g" % (steps[-1]["t"] - steps[-2]["t"]) if n >= 2 else os.environ.get("FLOW_DT", "-")
why = []
if rc != "0": why.append("rc=%s" % rc)
if not ended: why.append("no End")
if nan: why.append("nan/inf")
if fatal: why.append("FOAM FATAL/FPE")
if r is None or r["qin"] != r["qin"]: why.append("no flux data")
if why:
    verdict, code = "FAILED (%s)" % ", ".join(why), 3
elif r["steady"]:
    verdict, code = "STEADY", 0
else:
    verdict, code = "NOT-STEADY", 1
r = r or {"t": 0.0, "Ux": float("nan"), "p": float("nan"), "qin": float("nan"), "q": {},
          "mass": float("nan"), "change": float("nan"), "maxURes": float("nan")}
qo = r["q"].get("outlet", float("nan"))
qb = r["q"].get("branch", float("nan"))
extra = " ".join("%sFlux=%s" % (p, g(q)) for p, q in r["q"].items() if p not in ("outlet", "branch"))
print("flow: steps=%d simTime=%s wallTime=%s finalUxRes=%s finalPRes=%s inletFlux=%s outletFlux=%s "
      "branchFlux=%s %smassImbalance=%s fluxChange=%s maxURes=%s CoMax=%s deltaT=%s => %s" % (
          n, g(r["t"]), wall, g(r["Ux"]), g(r["p"]), g(r["qin"]), g(qo), g(qb),
          extra + " " if extra else "", g(r["mass"]), g(r["change"]), g(r["maxURes"]),
          g(max(cos)) if cos else "-", dtl, verdict))
sys.exit(code)
PY

MINTIME=$(python3 -c "import sys; print('%.6g' % (float(sys.argv[1]) * float(sys.argv[2]) / float(sys.argv[3])))" "$MINFT" "$LEN" "$U")
[ "$EARLY" = 1 ] || MINTIME=1e300
nsteps=$(python3 -c "import sys; print(round(float(sys.argv[1]) / float(sys.argv[2])))" "$ENDT" "$DT")
echo "flow: setup: cells=$NCELLS inletArea=$AIN D=$DIAM L=$LEN U=$U nu=$NU Re=$RE deltaT=$DT$([ "$DTFIXED" = 1 ] && echo ' (fixed)') (99.5%-cell estimate $DTREF) endTime=$ENDT (~$nsteps steps) earlyStop=$([ "$EARLY" = 1 ] && echo "after t=$MINTIME" || echo off) walls=$WALLS work=$work"
echo "setup: $meshinfo | $params" >> "$flog"

analyse() { python3 "$work/flow-analyse.py" "$1" "$work" "$INLET" "$OUTLETS" "$URES" "$FLUXTOL" "$MASSTOL" "$MINTIME" "${@:2}"; }

# ---------------------------------------------------------------- run
# The monitor runs every 15 s.  OpenFOAM re-reads a modified controlDict only
# when its time stamp is more than fileModificationSkew (10 s) newer than the
# one it read last, so controlDict is changed at most every 15 s, and touched
# again if a change has not been picked up.
t0=$(date +%s.%N)
icoFoam -case "$work" > "$work/log.icoFoam" 2>&1 &
pid=$!
trap 'kill "$pid" 2>/dev/null; exit 130' INT TERM
stopped=0; lastp=$(date +%s); lastm=$lastp; lastc=$lastp; curdt=$DT; pending=""
kv() { sed -n "s/^$1=//p" <<< "$mon"; }
while kill -0 "$pid" 2>/dev/null; do
    sleep 2
    now=$(date +%s)
    [ $((now - lastm)) -ge 15 ] || continue
    lastm=$now
    FLOW_STEP=$(grep -c '^Time = ' "$work/log.icoFoam" || true); export FLOW_STEP
    el=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN{printf "%.0f", b-a}')
    allowed=1; [ $stopped = 0 ] && [ -z "$pending" ] || allowed=0
    mon=$(analyse monitor "$curdt" "$CO" "$DTFIXED" "$allowed") || mon="progress=flow: progress: (monitor failed)"
    co=$(kv co)
    if [ -n "$pending" ]; then                # deltaT change requested: applied yet?
        if [ "$co" != nan ] && [ -n "$co" ]; then
            pending=""
        elif [ $((now - lastc)) -ge 15 ]; then
            touch "$work/system/controlDict"; lastc=$now
        fi
    fi
    if [ $((now - lastp)) -ge "${PROGRESS%.*}" ]; then
        lastp=$now
        p=$(kv progress); echo "${p/flow: progress:/flow: [${el}s]}"
    fi
    if [ "$(kv stop)" = 1 ] && [ $stopped = 0 ]; then
        sed -i 's/^stopAt .*/stopAt          writeNow;/' "$work/system/controlDict"
        stopped=1; lastc=$now
        echo "flow: steady criterion met at t=$(kv t) (${el}s); stopping (stopAt writeNow)"
        echo "early stop at ${el}s: $(kv progress)" >> "$flog"
    elif [ $stopped = 1 ] && [ $((now - lastc)) -ge 15 ]; then
        touch "$work/system/controlDict"; lastc=$now
    fi
    newdt=$(kv newdt)
    if [ -n "$newdt" ] && [ $stopped = 0 ] && [ -z "$pending" ] && [ $((now - lastc)) -ge 15 ]; then
        sed -i "s/^deltaT .*/deltaT          $newdt;/" "$work/system/controlDict"
        echo "flow: [${el}s] t=$(kv t) CoMax=$co at deltaT=$curdt (target $CO): deltaT -> $newdt"
        echo "deltaT $curdt -> $newdt at ${el}s t=$(kv t) (CoMax $co)" >> "$flog"
        curdt=$newdt; pending=1; lastc=$now
    fi
done
rc=0; wait "$pid" || rc=$?
trap - INT TERM
wall=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN{printf "%.0f", b-a}')
code=0
FLOW_DT=$curdt analyse final "$rc" "${wall}s" || code=$?
exit $code
