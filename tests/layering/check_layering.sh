#!/usr/bin/env bash
# The layering of docs/design.md §5, checked on the includes of every source file:
#   core/     no Qt, nothing above it
#   geodesy/  no Qt, nothing above it (it stands on core, beside it)
#   survey/   the orientation job: like core, no Qt; it may use core only
#   devices/  no widgets, nothing of app/ or ui/
#   app/      no widgets and nothing of ui/
#   apps/, tools/  the programs' main()s: they may use every layer
#   ui/       no serial port or Modbus, no SQL, no device internals (the turntable profile
#             header is the one devices/modbus file it may use), no physics modules (nor geodesy/)
# Prints every offending line and fails if there is one.
set -u
root=${1:?usage: check_layering.sh SOURCE_DIR}
cd "$root" || exit 2
status=0
check() {  # check DESCRIPTION PATTERN PATH... (files under PATHs whose include lines match fail)
    local what=$1 pattern=$2; shift 2
    local hits
    hits=$(grep -rnE --include='*.h' --include='*.cpp' "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]($pattern)" "$@" 2>/dev/null || true)
    if [ -n "$hits" ]; then
        echo "layering: $what"
        echo "$hits"
        status=1
    fi
}
widgets='QWidget|QtWidgets|QMainWindow|QDialog|QApplication|QPushButton|QLabel|QMessageBox|QtCharts|QChart'
check "core/ must not include Qt or upper layers" 'Q[A-Za-z]|Qt|geodesy/|survey/|devices/|app/|ui/' core
check "geodesy/ must not include Qt or upper layers" 'Q[A-Za-z]|Qt|survey/|devices/|app/|ui/' geodesy
check "survey/ must not include Qt or upper layers" 'Q[A-Za-z]|Qt|devices/|app/|ui/' survey
check "devices/ must not include widgets or upper layers" "$widgets|app/|ui/" devices
check "app/ must not include widgets or ui/" "$widgets|ui/" app
check "no library includes the programs (apps/, tools/)" "apps/|tools/" core geodesy survey devices app ui
check "ui/ must not do serial, SQL, device internals or physics" \
      'QSerialPort|QSerialBus|QModbus|QSql|geodesy/|devices/link/|devices/client/|devices/modbus/modbus_turntable|devices/protocol/|devices/sim/|core/simulator\.h|core/estimator\.h|core/analysis\.h|core/residuals\.h|core/epoch_builder\.h|core/find_pipeline\.h|core/recording/' ui
[ $status -eq 0 ] && echo "layering: ok"
exit $status
