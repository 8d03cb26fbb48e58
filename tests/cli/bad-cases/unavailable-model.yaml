name: unavailable-model
model: full3d
