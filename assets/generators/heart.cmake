# The heart asset (assets/heart.stl): regenerated and compared byte for byte by ctest.
bodyfit_add_asset_check(heart make_heart_stl heart.stl --spacing 1.7)
