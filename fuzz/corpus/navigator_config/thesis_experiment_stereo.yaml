motion: stereo
