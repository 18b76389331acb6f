# imulab-cli, run as the real binary.
foreach(t tst_cli tst_cli_checks tst_cli_io tst_cli_record tst_cli_store tst_cli_record_concurrent tst_cli_evidence tst_allan_agreement
          tst_cli_allan tst_cli_calibrate tst_cli_campaign tst_cli_vibration tst_cli_vibration_schedule tst_cli_vibration_import tst_cli_sinefit
          tst_cli_compare tst_cli_report)
  imulab_add_test(${t} ${t}.cpp)
  add_dependencies(${t} imulab-cli)
endforeach()
