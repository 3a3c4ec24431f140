# One API, one CPU worker, Redis and PostgreSQL. `docker compose up --build`, then
#   sparis-client --url http://127.0.0.1:8000 submit ROOM --wait
# More workers: `docker compose up --scale worker=3`. GPU workers: see docs/deploy.md.
x-sparis: &sparis
  build: .
  image: sparis:latest
  environment: &env
    SPARIS_EXECUTOR: celery
    SPARIS_BROKER_URL: redis://redis:6379/0
    SPARIS_DATABASE_URL: postgresql://sparis:sparis@postgres:5432/sparis
    SPARIS_DATA_DIR: /data
    SPARIS_MAX_RUNTIME_S: "43200"
  volumes:
    - sparis-data:/data            # the shared data folder: uploads, bundles, results
  depends_on:
    redis: { condition: service_healthy }
    postgres: { condition: service_healthy }
  restart: unless-stopped

services:
  api:
    <<: *sparis
    command: ["sparis", "serve", "--host", "0.0.0.0", "--port", "8000"]
    ports: ["8000:8000"]

  worker:
    <<: *sparis
    command: ["sparis", "worker", "--queues", "cpu"]
    environment:
      <<: *env
      SPARIS_JOB_THREADS: "4"
    healthcheck:                   # the image's check probes the API port; a worker is alive or not
      test: ["CMD", "python", "-c", "import os; os.kill(1, 0)"]
      interval: 30s
    stop_grace_period: 60s

  redis:
    image: redis:7-alpine
    command: ["redis-server", "--appendonly", "yes"]   # queued messages survive a Redis restart
    volumes: ["redis-data:/data"]
    healthcheck: { test: ["CMD", "redis-cli", "ping"], interval: 5s, retries: 10 }

  postgres:
    image: postgres:16-alpine
    environment:
      POSTGRES_USER: sparis
      POSTGRES_PASSWORD: sparis
      POSTGRES_DB: sparis
    volumes: ["postgres-data:/var/lib/postgresql/data"]
    healthcheck: { test: ["CMD", "pg_isready", "-U", "sparis"], interval: 5s, retries: 10 }

volumes:
  sparis-data:
  redis-data:
  postgres-data:
