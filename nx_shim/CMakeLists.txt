# nx_shim: the NX library (owned by the nx_shim work; see issue 2)
