# The GUI's tests, on the offscreen platform.
foreach(t tst_allanview tst_liveview tst_sixpositionwizard tst_sixpositiondevice tst_recorder tst_settingsdialog
          tst_devicepanel tst_unitsbrowser tst_reviewview tst_firstwindow tst_campaignpage tst_asdplot tst_trackerpage
          tst_stepeditor tst_signaltestpage)
  imulab_add_test(${t} ${t}.cpp GUI LIBS imulab_ui)
endforeach()
imulab_add_test(tst_translations tst_translations.cpp LIBS imulab_ui)
# These also start the imulab binary.
foreach(t tst_mainwindow tst_labdatabase tst_singleinstance)
  imulab_add_test(${t} ${t}.cpp GUI LIBS imulab_ui)
  add_dependencies(${t} imulab)
endforeach()
