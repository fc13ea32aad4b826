# assets/stent_palmaz_schatz.stl (see assets/README.md): regenerated and compared byte for byte.
bodyfit_add_asset_check(stent_palmaz_schatz make_stent_ps_stl stent_palmaz_schatz.stl --cells-around 720 --cells-along 1111)
