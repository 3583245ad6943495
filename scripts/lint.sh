#!/usr/bin/env bash
# Checks formatting (clang-format, no diff allowed) and tidiness (clang-tidy with the repo's
# .clang-tidy; any warning fails) with the installed (Debian 12: 14.x) tools. CI runs it.
#
# Usage: scripts/lint.sh [--format-only | --tidy-only] [--tests]
#   --format-only   clang-format only (needs no build directory)
#   --tidy-only     clang-tidy only
#   --tests         clang-tidy also checks tests/ (not in CI: about 40 % more time, and the
#                   tests are not clean yet)
#
# clang-format checks every tracked .cpp and .h. clang-tidy reads build/lint-db/
# compile_commands.json, which this script configures (the release preset without unity batches;
# nothing is built), and checks every tracked .cpp in src/, app/, cli/ and bench/, LINT_JOBS at a
# time (default: the number of cores); about 7 s of CPU per file. A file whose content, project
# headers, compile command, .clang-tidy and clang-tidy version are all unchanged since a run
# that checked it is not checked again: its result comes from ~/.cache/skein/clang-tidy (see
# below). Full output goes to build/lint/; the summary lists each warning once (a header's
# warning is reported by every file that includes it).
# Environment: LINT_JOBS, LINT_BUILD_DIR (a configured build instead of build/lint-db),
# LINT_CACHE=0 (check every file), LINT_CACHE_DIR, CLANG_FORMAT, CLANG_TIDY.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

do_format=1
do_tidy=1
dirs=(src app cli bench)
for arg in "$@"; do
  case "$arg" in
    --format-only) do_tidy=0 ;;
    --tidy-only) do_format=0 ;;
    --tests) dirs+=(tests) ;;
    *) echo "usage: scripts/lint.sh [--format-only | --tidy-only] [--tests]" >&2; exit 2 ;;
  esac
done

clang_format=${CLANG_FORMAT:-clang-format}
clang_tidy=${CLANG_TIDY:-clang-tidy}
build_dir=${LINT_BUILD_DIR:-build/lint-db}
jobs=${LINT_JOBS:-$(nproc)}
out=build/lint
mkdir -p "$out"

need() {
  command -v "$1" > /dev/null || { echo "lint: $1 not found; install it: scripts/install_deps.sh" >&2; exit 2; }
}

failed=()

# --- clang-format --------------------------------------------------------------------------
if [ "$do_format" = 1 ]; then
  need "$clang_format"
  start=$SECONDS
  mapfile -t files < <(git ls-files '*.cpp' '*.h')
  "$clang_format" --dry-run --Werror "${files[@]}" > "$out/clang-format.log" 2>&1 || true
  mapfile -t unformatted < <(sed -n 's/^\(.*\):[0-9]*:[0-9]*: error: code should be clang-formatted.*/\1/p' \
                               "$out/clang-format.log" | sort -u)
  # Anything else clang-format says (an unreadable file, a bad .clang-format) is an error too.
  other=$(grep -v -e 'code should be clang-formatted' -e '^ *^' "$out/clang-format.log" \
            | grep -E '(error|warning):' || true)
  echo "== clang-format ($("$clang_format" --version | grep -o '[0-9][0-9.]*' | head -1)):" \
       "${#files[@]} files, ${#unformatted[@]} not formatted ($((SECONDS - start)) s)"
  for f in "${unformatted[@]}"; do
    echo "   $f: $(grep -c "^$f:[0-9]*:[0-9]*: error: code should be clang-formatted" "$out/clang-format.log") place(s)"
  done
  if [ ${#unformatted[@]} -gt 0 ]; then
    echo "   fix: clang-format -i ${unformatted[*]}"
    failed+=("format: ${#unformatted[@]} file(s)")
  fi
  if [ -n "$other" ]; then
    echo "$other" | sed 's/^/   /'
    failed+=("clang-format errors")
  fi
fi

# --- clang-tidy ----------------------------------------------------------------------------
if [ "$do_tidy" = 1 ]; then
  need "$clang_tidy"
  if [ -z "${LINT_BUILD_DIR:-}" ]; then
    # The release configuration without unity batches (src/CMakeLists.txt), so that the compile
    # database names every source itself; configuring only, nothing is built there.
    cmake --preset release -B "$build_dir" -DSKEIN_UNITY=OFF -DSKEIN_CCACHE=OFF \
      > "$out/configure.log" 2>&1 || { cat "$out/configure.log" >&2; exit 2; }
  fi
  db=$build_dir/compile_commands.json
  if [ ! -f "$db" ]; then
    echo "lint: $db not found; configure it: cmake --preset release -B $build_dir -DSKEIN_UNITY=OFF" >&2
    exit 2
  fi
  start=$SECONDS
  mapfile -t all < <(git ls-files "${dirs[@]/%//*.cpp}")
  # Only files the build compiles (app/ is absent when configured with SKEIN_BUILD_APP=OFF):
  # clang-tidy's fallback flags for a file outside the database would only give bogus errors.
  # A set, not a pipe into grep -q: under pipefail, grep leaving early can kill the writer with
  # SIGPIPE, and the file would be skipped though it is there (it happened).
  declare -A in_db=()
  while IFS= read -r f; do in_db["$f"]=1; done < <(sed -n 's/^ *"file": "\(.*\)",\{0,1\}$/\1/p' "$db")
  files=()
  skipped=()
  for f in "${all[@]}"; do
    if [ -n "${in_db["$root/$f"]:-}" ]; then files+=("$f"); else skipped+=("$f"); fi
  done
  if [ ${#files[@]} = 0 ]; then echo "lint: no file to check is in $db" >&2; exit 2; fi
  rm -rf "$out/tidy" "$out/cmds"
  mkdir -p "$out/tidy" "$out/cmds"
  # Each file's first compile command (a file in two targets is checked with the first, as
  # clang-tidy does), JSON-unescaped, in $out/cmds/<file>.cmd, and its directory in .dir.
  awk -v dest="$out/cmds" -v root="$root/" '
    function unjson(s) { gsub(/\\"/, "\"", s); gsub(/\\\\/, "\\", s); return s }
    /^ *"directory": / { d = $0; sub(/^ *"directory": "/, "", d); sub(/",?$/, "", d) }
    /^ *"command": / { c = $0; sub(/^ *"command": "/, "", c); sub(/",?$/, "", c) }
    /^ *"file": / {
      f = $0; sub(/^ *"file": "/, "", f); sub(/",?$/, "", f)
      if (index(f, root) != 1 || seen[f]++) next
      rel = substr(f, length(root) + 1); gsub(/\//, "_", rel)
      print unjson(c) > (dest "/" rel ".cmd"); close(dest "/" rel ".cmd")
      print d > (dest "/" rel ".dir"); close(dest "/" rel ".dir")
    }' "$db"
  # The result cache: a file's clang-tidy output is kept under a key made of everything it
  # depends on: the tool's version, .clang-tidy, the compile command (the checkout's path taken
  # out, so that a clone elsewhere hits it), and the content of the file and of every project
  # header it includes (found with the compiler's -MM). An unchanged file is not checked again.
  # LINT_CACHE=0 checks every file (and refreshes the cache).
  cache=${LINT_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/skein/clang-tidy}
  use_cache=${LINT_CACHE:-1}
  mkdir -p "$cache"
  tidy_args=(--quiet --warnings-as-errors="*" --extra-arg=-Wno-error)
  tool_key=$( { "$clang_tidy" --version; cat .clang-tidy; echo "${tidy_args[*]}"; } | sha256sum | cut -c1-64)
  # One clang-tidy per file, $jobs at a time; each file's output and exit code in its own log.
  # -Wno-error: a build configured with SKEIN_WERROR=ON has -Werror in its compile commands,
  # which would turn clang's own warnings (not the .clang-tidy checks) into errors here.
  export clang_tidy build_dir out root cache use_cache tool_key
  printf '%s\0' "${files[@]}" | xargs -0 -n1 -P "$jobs" bash -c '
    name=${1//\//_}
    log=$out/tidy/$name.log
    t0=$EPOCHREALTIME
    cmd=$(< "$out/cmds/$name.cmd")
    dir=$(< "$out/cmds/$name.dir")
    # The project files it reads: the compiler lists them (-MM leaves out system headers).
    deps=$(cd "$dir" && eval "$(sed -E "s/ -o [^ ]+//; s/ -c / /" <<< "$cmd") -MM -MT _" 2> /dev/null \
             | tr " \\\\" "\n\n" | sed "/^_:$/d; /^$/d") || deps=""
    key=""
    if [ -n "$deps" ]; then
      key=$( { echo "$tool_key"; echo "${cmd//$root/@ROOT@}";
               (cd "$dir" && realpath -e $deps) | sort -u | grep "^$root/" | while read -r d; do
                 echo "${d#"$root"/} $(sha256sum < "$d" | cut -c1-64)"; done; } \
             | sha256sum | cut -c1-64)
    fi
    hit=0
    if [ -n "$key" ] && [ "$use_cache" = 1 ] && [ -f "$cache/$key.rc" ]; then
      sed "s#@ROOT@#$root#g" "$cache/$key.log" > "$log" && read -r rc < "$cache/$key.rc" && hit=1
      touch "$cache/$key.rc" "$cache/$key.log"
    fi
    if [ "$hit" = 0 ]; then
      "$clang_tidy" -p "$build_dir" --quiet --warnings-as-errors="*" --extra-arg=-Wno-error "$1" \
        > "$log" 2>&1 && rc=0 || rc=$?
      # Kept: a clean result, or one with diagnostics; not a run that failed without saying why
      # (a crash, no memory), which the next run should try again.
      if [ -n "$key" ] && { [ "$rc" = 0 ] || grep -qE ": (warning|error): " "$log"; }; then
        sed "s#$root#@ROOT@#g" "$log" > "$cache/$key.log.tmp.$$" && echo "$rc" > "$cache/$key.rc.tmp.$$" &&
          mv "$cache/$key.log.tmp.$$" "$cache/$key.log" && mv "$cache/$key.rc.tmp.$$" "$cache/$key.rc"
      fi
    fi
    echo "$1 $rc $(awk -v a="$t0" -v b="$EPOCHREALTIME" "BEGIN { printf \"%.1f\", b - a }") $hit" > "$log.rc"' _
  # Entries no run has used for 30 days go.
  find "$cache" -type f -mtime +30 -delete 2> /dev/null || true
  hits=$(cat "$out"/tidy/*.rc | awk '$4 == 1' | wc -l)
  cat "$out"/tidy/*.log > "$out/clang-tidy.log" 2>/dev/null || true
  # Diagnostics as path:line:col: level: message [check], paths relative to the repo, each once.
  diags=$(sed -n 's#^\(/[^:]*\):\([0-9]*\):\([0-9]*\): \(warning\|error\): \(.*\) \[\([^]]*\)\]$#\1:\2:\3: \6: \5#p' \
            "$out"/tidy/*.log | sed "s#^$root/##" | sed 's/,-warnings-as-errors//' | sort -t: -k1,1 -k2,2n -k3,3n | uniq)
  parse_errors=$(echo "$diags" | grep ': clang-diagnostic-error: ' || true)
  warnings=$(echo "$diags" | grep -v -e ': clang-diagnostic-error: ' -e '^$' || true)
  # A file whose clang-tidy failed without reporting a diagnostic (crash, bad flags).
  crashed=()
  unparsable=()
  for rc in "$out"/tidy/*.rc; do
    read -r f code _ < "$rc"
    log=${rc%.rc}
    if grep -q 'clang-diagnostic-error' "$log"; then unparsable+=("$f");
    elif [ "$code" != 0 ] && ! grep -qE ': (warning|error): ' "$log"; then crashed+=("$f"); fi
  done
  slowest=$(sort -k3 -n -r "$out"/tidy/*.rc | awk 'NR <= 3 {printf "%s%s %ss", sep, $1, $3; sep=", "}')
  echo "== clang-tidy ($("$clang_tidy" --version | grep -o 'version [0-9.]*' | cut -d' ' -f2)):" \
       "${#files[@]} files from $db, $hits unchanged (results from $cache), $jobs jobs" \
       "($((SECONDS - start)) s; slowest: $slowest)"
  if [ ${#skipped[@]} -gt 0 ]; then
    echo "   not in the compile database, not checked: ${skipped[*]}"
  fi
  if [ ${#unparsable[@]} -gt 0 ]; then
    echo "   could not parse ${#unparsable[@]} file(s) (compiler errors, so their checks are incomplete):"
    echo "$parse_errors" | sed 's/^/     /'
    echo "   (clang 14 cannot use libstdc++ 12's range views, std::views::* or std::ranges::*_view"
    echo "    or subrange: LLVM issue 44178, fixed in clang 16. std::ranges algorithms and std::span"
    echo "    are fine; for reverse iteration use an rbegin()/rend() loop.)"
    failed+=("tidy: ${#unparsable[@]} unparsable file(s)")
  fi
  if [ ${#crashed[@]} -gt 0 ]; then
    echo "   clang-tidy failed without a diagnostic on: ${crashed[*]} (see $out/tidy/)"
    failed+=("tidy: ${#crashed[@]} failed run(s)")
  fi
  if [ -n "$warnings" ]; then
    n=$(echo "$warnings" | wc -l)
    echo "   $n warning(s) (path:line:col: check: message):"
    echo "$warnings" | sed 's/^/     /'
    echo "   by check:"
    echo "$warnings" | awk -F': ' '{print $2}' | sort | uniq -c | sort -rn | sed 's/^/     /'
    failed+=("tidy: $n warning(s)")
  fi
  echo "   full output: $out/clang-tidy.log"
fi

if [ ${#failed[@]} -gt 0 ]; then
  echo "lint: FAILED ($(IFS=';'; echo "${failed[*]}" | sed 's/;/; /g'))"
  exit 1
fi
echo "lint: OK"
