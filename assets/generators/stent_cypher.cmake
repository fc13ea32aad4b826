# assets/stent_cypher.stl (see assets/README.md): regenerated and compared byte for byte.
bodyfit_add_asset_check(stent_cypher make_stent_cypher_stl stent_cypher.stl --cells-around 720 --cells-along 1008)
