# sdm batch as a Kubernetes Indexed Job (see docs/cluster.md): 4 pods, one shard each. Kubernetes
# gives pod i JOB_COMPLETION_INDEX=i, which sdm batch reads as its shard index.
#
#   kubectl apply -f docs/cluster/sdm-batch-indexed-job.yaml
#   kubectl wait --for=condition=complete --timeout=24h job/sdm-batch
#
# The merge runs after all 4 shards have completed, once, anywhere the volume is mounted:
#   sdm batch --summarize /data/out          (e.g. in a pod, or a second Job, mounting sdm-data)
#
# The volume holds the inputs (/data/targets.csv and the targets it names, paths relative to it)
# and the outputs (/data/out); all 4 pods mount it at once, so it must be ReadWriteMany (NFS,
# CephFS, a cloud file share). The image is one of your own with sdm on its PATH.
apiVersion: batch/v1
kind: Job
metadata:
  name: sdm-batch
spec:
  completionMode: Indexed
  completions: 4      # the shard count: keep equal to --shard-count below
  parallelism: 4      # shards running at once (fewer is fine: the rest wait)
  backoffLimit: 4     # retries, over all shards: a failed shard's pod is retried with its index
  template:
    spec:
      restartPolicy: Never
      containers:
        - name: sdm
          image: sdm:latest
          command: ["sdm", "batch", "sphere:L2", "--manifest", "/data/targets.csv", "-o", "/data/out",
                    "--shard-count", "4", "--jobs", "2"]
          resources:
            requests:
              cpu: "2"        # matches --jobs: one fit per core
              memory: 2Gi
          volumeMounts:
            - name: data
              mountPath: /data
      volumes:
        - name: data
          persistentVolumeClaim:
            claimName: sdm-data
