# excitation: the test signals of a frequency response (multisine, logarithmic chirp,
# stepped sines), played one sample per tick from the same generators the estimators of
# pneuma_freqresp read them with; `pneuma freqresp` adds one to the graph it measures.
pneuma_add_plugin(excitation SOURCES excitation_blocks.cpp LIBS pneuma_freqresp)
