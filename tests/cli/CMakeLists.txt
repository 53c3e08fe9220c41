# The railwear command line: output forms the issues fix, and clear errors for bad input.
set(RW $<TARGET_FILE:railwear>)
set(CASES ${PROJECT_SOURCE_DIR}/examples/contact)

add_test(NAME cli_geometry_table
  COMMAND ${RW} geometry --wheel S1002 --rail 60E1 --inclination 1:40 --gauge 1435
          --back-to-back 1360 --radius 460 --y 0:0.5:10)
set_tests_properties(cli_geometry_table PROPERTIES PASS_REGULAR_EXPRESSION
  "y_mm,side,point,rail_y_mm,wheel_y_mm,contact_angle_rad,rolling_radius_mm,roll_rad\n0.0000,left,1,")
add_test(NAME cli_geometry_conicity COMMAND ${RW} geometry --y 0)
set_tests_properties(cli_geometry_conicity PROPERTIES PASS_REGULAR_EXPRESSION
  "equivalent conicity at 3 mm amplitude: 0\\.1[5-9]")

add_test(NAME cli_contact_manchester COMMAND ${RW} contact ${CASES}/manchester-a22.xml
         --profile-dir ${RAILWEAR_SHARED_DATA_DIR}/contact-profiles)
set_tests_properties(cli_contact_manchester PROPERTIES PASS_REGULAR_EXPRESSION
  "case,side,patch,y_mm,yaw_mrad,roll_rad,y_rail_mm,y_wheel_mm,contact_angle_rad,fn_N,fx_N,fs_N,mn_Nmm,area_mm2,length_mm,width_mm,pmax_MPa,fric_power_W\n1,left,1,0.0000,")
if(NOT EXISTS ${RAILWEAR_SHARED_DATA_DIR}/contact-profiles/MBench_S1002_v3.prw)
  set_tests_properties(cli_contact_manchester PROPERTIES DISABLED TRUE)
endif()

# Generated profiles stand in for the benchmark files.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/generated.xml
"<railwear-contact>
  <profiles wheel=\"S1002\" rail=\"60E1\"/>
  <track inclination=\"1:40\"/>
  <case id=\"a\" y-mm=\"2\" yaw-rad=\"0.0048\" fz-N=\"10000\" vx-mm-s=\"2000\" pitch-rate-rad-s=\"-4.346\"/>
</railwear-contact>
")
add_test(NAME cli_contact_generated_profiles COMMAND ${RW} contact ${CMAKE_CURRENT_BINARY_DIR}/generated.xml)
set_tests_properties(cli_contact_generated_profiles PROPERTIES PASS_REGULAR_EXPRESSION "\na,left,1,2.0000,.*\na,right,1,2.0000,")

file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad.xml
"<railwear-contact>
  <profiles wheel=\"S1002\" rail=\"60E1\"/>
  <case id=\"a\" y-mm=\"two\" fz-N=\"10000\" vx-mm-s=\"2000\" pitch-rate-rad-s=\"-4.3\"/>
</railwear-contact>
")
add_test(NAME cli_contact_bad_number COMMAND ${RW} contact ${CMAKE_CURRENT_BINARY_DIR}/bad.xml)
set_tests_properties(cli_contact_bad_number PROPERTIES PASS_REGULAR_EXPRESSION
  "railwear: .*bad.xml:3: <case> y-mm: expected a number, found 'two'")

file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/unknown.xml
"<railwear-contact>
  <profiles wheel=\"S1002\" rail=\"60E1\" rial=\"x\"/>
</railwear-contact>
")
add_test(NAME cli_contact_unknown_attribute COMMAND ${RW} contact ${CMAKE_CURRENT_BINARY_DIR}/unknown.xml)
set_tests_properties(cli_contact_unknown_attribute PROPERTIES PASS_REGULAR_EXPRESSION
  "unknown.xml:2: <profiles> rial: unknown attribute")

add_test(NAME cli_geometry_bad_profile COMMAND ${RW} geometry --wheel /nonexistent/w.prw)
set_tests_properties(cli_geometry_bad_profile PROPERTIES PASS_REGULAR_EXPRESSION
  "railwear: /nonexistent/w.prw: cannot open file")

# Wear control parameters: the header and values the wear issue fixes.
add_test(NAME cli_params_s1002 COMMAND ${RW} params S1002 --wheel)
set_tests_properties(cli_params_s1002 PROPERTIES PASS_REGULAR_EXPRESSION
  "^name,value_mm\nSd,32\\.500\nSh,28\\.000\nqR,10\\.794\nSt,32\\.500\n$")
add_test(NAME cli_params_rail_needs_reference COMMAND ${RW} params 60E1 --rail)
set_tests_properties(cli_params_rail_needs_reference PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_params_rail_against_itself COMMAND ${RW} params 60E1 --rail --reference 60E1)
set_tests_properties(cli_params_rail_against_itself PROPERTIES PASS_REGULAR_EXPRESSION
  "W1,-?0\\.000\nW2,-?0\\.000\nW3,-?0\\.000\nW4,-?0\\.000")
add_test(NAME cli_params_rail_aligned COMMAND ${RW} params 60E1 --rail --reference 60E1 --align)
set_tests_properties(cli_params_rail_aligned PROPERTIES PASS_REGULAR_EXPRESSION
  "W1,-?0\\.000\nW2,-?0\\.000\nW3,-?0\\.000\nW4,-?0\\.000")

# The loaded 18-100 at 40 km/h: its fastest modes are the wheelsets' spin against longitudinal
# creep, slowed fourfold by the vehicle file's spin-inertia-factor to the pace of the lateral
# creep (3209/s): they bound Runge-Kutta-Merson's step near 1.08 ms (0.46 ms unscaled).
add_test(NAME cli_modes_freight
  COMMAND ${RW} modes ${PROJECT_SOURCE_DIR}/examples/vehicles/freight-18-100.xml --speed 40 --settle 0.5)
set_tests_properties(cli_modes_freight PROPERTIES PASS_REGULAR_EXPRESSION
  "mode,real_1_s,imag_1_s,frequency_Hz,damping_ratio,merson_step_ms,carried_by\n1,-3[23][0-9][0-9]\\.[0-9]+,0\\.000,0\\.000,1\\.0000,1\\.[01][0-9]*,\"wheelset [1-4] spin")
