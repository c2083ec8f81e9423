# bangbang on Kubernetes: a Deployment of stateless replicas, a Service in front of
# them, and a HorizontalPodAutoscaler that adds replicas under CPU load.
#
# Every answer is a pure function of the request, so any replica can answer any
# request, and GET answers carry Cache-Control and ETag headers: a CDN or shared cache
# in front of the Service answers a classroom's repeated questions itself.
#
#   kubectl apply -f deploy/kubernetes.yaml
#   kubectl scale deployment/bangbang --replicas=4     (or let the autoscaler decide)
#
# The image is the one the Dockerfile builds (docker build -t bangbang .); push it to
# your registry and set `image:` below. CI checks this file with kubernetes-validate.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: bangbang
  labels:
    app.kubernetes.io/name: bangbang
spec:
  replicas: 2
  selector:
    matchLabels:
      app.kubernetes.io/name: bangbang
  template:
    metadata:
      labels:
        app.kubernetes.io/name: bangbang
    spec:
      automountServiceAccountToken: false
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      # SIGTERM, then at most BANGBANG_SHUTDOWN_GRACE (8 s) for requests in flight.
      terminationGracePeriodSeconds: 10
      containers:
        - name: bangbang
          image: bangbang:latest
          imagePullPolicy: IfNotPresent
          args: ["serve", "--addr", "0.0.0.0:8080"]
          env:
            - name: BANGBANG_SHUTDOWN_GRACE
              value: "8"
            - name: BANGBANG_CACHE_MAX_AGE
              value: "86400"
            - name: RUST_LOG
              value: info
          ports:
            - name: http
              containerPort: 8080
              protocol: TCP
          readinessProbe:
            httpGet:
              path: /healthz
              port: http
            periodSeconds: 5
            timeoutSeconds: 2
            failureThreshold: 2
          livenessProbe:
            httpGet:
              path: /healthz
              port: http
            initialDelaySeconds: 5
            periodSeconds: 10
            timeoutSeconds: 3
            failureThreshold: 3
          resources:
            requests:
              cpu: 250m
              memory: 32Mi
            limits:
              cpu: "1"
              memory: 128Mi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            privileged: false
            capabilities:
              drop: ["ALL"]
---
apiVersion: v1
kind: Service
metadata:
  name: bangbang
  labels:
    app.kubernetes.io/name: bangbang
spec:
  selector:
    app.kubernetes.io/name: bangbang
  ports:
    - name: http
      port: 80
      targetPort: http
      protocol: TCP
---
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: bangbang
  labels:
    app.kubernetes.io/name: bangbang
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: bangbang
  minReplicas: 2
  maxReplicas: 10
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
