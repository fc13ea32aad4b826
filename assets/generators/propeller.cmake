# The propeller asset (assets/propeller.stl): regenerated and compared byte for byte by ctest.
bodyfit_add_asset_check(propeller make_propeller_stl propeller.stl
  --blades 12 --chord-intervals 36 --span-intervals 40 --hub-segments 96)
