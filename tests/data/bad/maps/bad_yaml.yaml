image: small.pgm
resolution: [1
