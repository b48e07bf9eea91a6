#!/bin/sh
# The tables and coverage plots of run.sh's logs: each log's database (ompl_benchmark_statistics, in a scratch
# folder), then benchmarks/python/team_table.py per map. Usage: tables.sh, from this folder.
set -e
DB=$(mktemp -d)
trap 'rm -rf "$DB"' EXIT
for log in */robots*/*.log.gz; do
    map=$(dirname "$(dirname "$log")") team=$(basename "$(dirname "$log")")
    mkdir -p "$DB/$map"
    gunzip -c "$log" > "$DB/$map/$team.log"
    ompl_benchmark_statistics "$DB/$map/$team.log" -d "$DB/$map/$team.db" > /dev/null
done
table() {  # table MAP LABEL=DB...
    map=$1
    shift
    here=$(pwd)
    (cd "$DB/$map" && /usr/bin/python3 "$here/../../python/team_table.py" --plot "$here/$map.png" "$@") > $map.md
}
for map in maze_20x20 nav2_depot; do
    table $map 1=robots1.db 2/reduce_utility=robots2.db 2/reduce_utility/10=robots2_10m.db \
        2/assignment=robots2_assignment.db 4/reduce_utility=robots4.db 4/reduce_utility/10=robots4_10m.db \
        4/assignment=robots4_assignment.db
done
table willow-full 1=robots1.db 2/reduce_utility=robots2.db 4/reduce_utility=robots4.db
