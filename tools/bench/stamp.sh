# Sourced by the benchmark scripts that write a docs page: what the page's stamp names.
# bench_commit: the commit checked out now (and whether tracked files differ from it);
# bench_machine: cores, CPU, memory, OS and the date.
bench_commit="$(git rev-parse --short HEAD)"
[ -z "$(git status --porcelain --untracked-files=no)" ] || bench_commit="$bench_commit with uncommitted changes"
bench_machine="$(nproc) cores ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)), $(free -g | awk '/^Mem:/{print $2}') GiB, $(. /etc/os-release && echo "$PRETTY_NAME"), $(date -u +%Y-%m-%d)"
