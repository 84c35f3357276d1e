# Golden case: a small star_field bake (dome image and equirectangular star map).
seed: 42
bake:
  stars:
    generator: star_field
    size: 128
    count: 300
    radius: 0.9
    equirect_width: 256
    equirect_stars: 2000
